// The C accessors of mdptrack/tables/table1.h over the generated C++ table (table1.hpp), so
// the blob exists once, in the generated file that `mdptrack pack` writes.
#include "mdptrack/tables/table1.h"

#include "mdptrack/table/table_format.hpp"
#include "table1.hpp"

// The generated array's alignment is the packer's kBlobAlignBytes, which satisfies the loader.
static_assert(mdptrack::table::kBlobAlignBytes % mdptrack::table::kLoadAlignBytes == 0);

extern "C" const uint8_t* mdptrack_table1_data(void) {
  return mdptrack::tables::Table1Blob().data();
}

extern "C" size_t mdptrack_table1_size(void) { return mdptrack::tables::Table1Blob().size(); }
