#include "mdptrack/table/crc32.hpp"

#include <array>

namespace mdptrack::table {
namespace {

constexpr std::array<uint32_t, 16> MakeNibbleTable() {
  std::array<uint32_t, 16> t{};
  for (uint32_t n = 0; n < 16U; ++n) {
    uint32_t c = n;
    for (int bit = 0; bit < 4; ++bit) c = (c & 1U) != 0U ? (c >> 1) ^ 0xEDB88320U : c >> 1;
    t[n] = c;
  }
  return t;
}

constexpr std::array<uint32_t, 16> kNibbleTable = MakeNibbleTable();

}  // namespace

uint32_t Crc32Update(uint32_t state, std::span<const uint8_t> bytes) {
  for (const uint8_t b : bytes) {
    state ^= b;
    state = (state >> 4) ^ kNibbleTable[state & 0xFU];
    state = (state >> 4) ^ kNibbleTable[state & 0xFU];
  }
  return state;
}

uint32_t Crc32(std::span<const uint8_t> bytes) {
  return Crc32Final(Crc32Update(kCrc32Init, bytes));
}

}  // namespace mdptrack::table
