#pragma once
/// The generated C++ form of a packed table: a const, 16-byte aligned array in the `.tables`
/// section, plus its small header. Deterministic: the same blob and provenance give the same
/// text (no time stamps, no absolute paths).

#include <cstdint>
#include <span>
#include <string>

namespace mdptrack::pack {

struct GeneratedNames {
  std::string stem;      ///< File stem, e.g. "table1" (header is "<stem>.hpp").
  std::string function;  ///< Accessor, e.g. "Table1Blob".
  std::string command;   ///< The command that made it, for the notice.
  std::string config;    ///< The config it came from (source-relative path), for the notice.
};

/// "table1" -> "Table1Blob"; non-alphanumerics are dropped.
[[nodiscard]] std::string FunctionNameForStem(const std::string& stem);

/// The .cpp text: notice (command, config, model hash, size, CRCs), the array, the accessor.
[[nodiscard]] std::string GenerateTableCpp(std::span<const uint8_t> blob,
                                           const GeneratedNames& names);

/// The .hpp text declaring `std::span<const uint8_t> <function>()` in mdptrack::tables.
[[nodiscard]] std::string GenerateTableHpp(const GeneratedNames& names);

/// Whether `name` can name a C table: 1 to 64 characters of [a-z0-9_], starting with a letter
/// (it becomes mdptrack_<name>_data, mdptrack_<name>_size and the file <name>.c).
[[nodiscard]] bool IsCTableName(const std::string& name);

/// The .c text for C and C++ firmware: notice, the array in section `.tables.<stem>` with
/// table::kBlobAlignBytes alignment, and `const uint8_t* mdptrack_<stem>_data(void)`,
/// `size_t mdptrack_<stem>_size(void)`. names.stem must satisfy IsCTableName.
[[nodiscard]] std::string GenerateTableC(std::span<const uint8_t> blob,
                                         const GeneratedNames& names);

/// The .h text declaring the two accessors of GenerateTableC (extern "C" for C++).
[[nodiscard]] std::string GenerateTableH(const GeneratedNames& names);

}  // namespace mdptrack::pack
