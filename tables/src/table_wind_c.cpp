// The C accessors of mdptrack/tables/table_wind.h over the generated C++ table (table_wind.hpp), so
// the blob exists once, in the generated file that `mdptrack pack` writes.
#include "mdptrack/tables/table_wind.h"

#include "mdptrack/table/table_format.hpp"
#include "table_wind.hpp"

// The generated array's alignment is the packer's kBlobAlignBytes, which satisfies the loader.
static_assert(mdptrack::table::kBlobAlignBytes % mdptrack::table::kLoadAlignBytes == 0);

extern "C" const uint8_t* mdptrack_table_wind_data(void) {
  return mdptrack::tables::TableWindBlob().data();
}

extern "C" size_t mdptrack_table_wind_size(void) {
  return mdptrack::tables::TableWindBlob().size();
}
