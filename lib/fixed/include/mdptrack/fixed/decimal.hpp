#pragma once
/// Exact decimal text of fixed-point values, for protocols whose host and MCU ends must print
/// the same bytes (the `guide` replies). Freestanding: no heap, no float, bounded loops.

#include <cstddef>
#include <cstdint>

namespace mdptrack::fixed {

/// Bytes FormatQ16Decimal needs at most: sign, 5 integer digits, '.', 16 fraction digits.
inline constexpr std::size_t kQ16DecimalMaxBytes = 23;

/// Writes value_q16 / 65536 as its exact decimal (every Q16 value has one with at most 16
/// fraction digits): trailing zeros dropped, at least one fraction digit ("-0.098175048828125",
/// "0.0", "-32768.0"). Writes no NUL. Returns the length, or 0 when `out` is null or
/// `capacity_bytes` < kQ16DecimalMaxBytes (nothing written).
[[nodiscard]] std::size_t FormatQ16Decimal(int32_t value_q16, char* out,
                                           std::size_t capacity_bytes);

}  // namespace mdptrack::fixed
