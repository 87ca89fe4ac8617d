// GENERATED FILE, DO NOT EDIT. Made by `mdptrack pack --policy table1.policy --config tables/configs/table1.json`
// from config tables/configs/table1.json (packed table format of lib/table).
#pragma once

#include <cstdint>
#include <span>

namespace mdptrack::tables {

/// The packed table blob (lib/table format), in flash section .tables, 16-byte aligned.
/// Load it with mdptrack::table::Load before use.
[[nodiscard]] std::span<const uint8_t> Table1Blob();

}  // namespace mdptrack::tables
