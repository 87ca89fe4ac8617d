// GENERATED FILE, DO NOT EDIT. Made by `mdptrack pack --policy table_wind.policy --config tables/configs/table_wind.json`
// from config tables/configs/table_wind.json (packed table format of lib/table).
#pragma once

#include <cstdint>
#include <span>

namespace mdptrack::tables {

/// The packed table blob (lib/table format), in flash section .tables, 16-byte aligned.
/// Load it with mdptrack::table::Load before use.
[[nodiscard]] std::span<const uint8_t> TableWindBlob();

}  // namespace mdptrack::tables
