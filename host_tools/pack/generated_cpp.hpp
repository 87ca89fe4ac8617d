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

}  // namespace mdptrack::pack
