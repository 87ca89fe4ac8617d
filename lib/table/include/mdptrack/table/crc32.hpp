#pragma once
/// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, init and final xor 0xFFFFFFFF), the
/// checksum of the table header and payload. Nibble-table implementation: 64 bytes of flash,
/// two table look-ups per byte, no heap.

#include <cstddef>
#include <cstdint>
#include <span>

namespace mdptrack::table {

/// CRC-32 of `bytes`. Crc32 of "123456789" is 0xCBF43926.
[[nodiscard]] uint32_t Crc32(std::span<const uint8_t> bytes);

/// Continues a CRC: Crc32Update(Crc32Update(kCrc32Init, a), b) finalised with Crc32Final
/// equals Crc32(a ++ b).
inline constexpr uint32_t kCrc32Init = 0xFFFFFFFFU;
[[nodiscard]] uint32_t Crc32Update(uint32_t state, std::span<const uint8_t> bytes);
[[nodiscard]] constexpr uint32_t Crc32Final(uint32_t state) { return state ^ 0xFFFFFFFFU; }

}  // namespace mdptrack::table
