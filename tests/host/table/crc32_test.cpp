#include "mdptrack/table/crc32.hpp"

#include <CppUTest/TestHarness.h>

#include <array>
#include <cstdint>

namespace mdptrack::table {

TEST_GROUP(Crc32){};

TEST(Crc32, MatchesTheStandardCheckValue) {
  const std::array<uint8_t, 9> digits = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  UNSIGNED_LONGS_EQUAL(0xCBF43926U, Crc32(digits));
}

TEST(Crc32, EmptyInputIsZero) { UNSIGNED_LONGS_EQUAL(0U, Crc32({})); }

TEST(Crc32, UpdateInPiecesEqualsOneShot) {
  const std::array<uint8_t, 9> digits = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  const std::span<const uint8_t> all(digits);
  const uint32_t pieces =
      Crc32Final(Crc32Update(Crc32Update(kCrc32Init, all.subspan(0, 4)), all.subspan(4)));
  UNSIGNED_LONGS_EQUAL(Crc32(all), pieces);
}

}  // namespace mdptrack::table
