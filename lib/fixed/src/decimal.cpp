#include "mdptrack/fixed/decimal.hpp"

namespace mdptrack::fixed {

std::size_t FormatQ16Decimal(int32_t value_q16, char* out, std::size_t capacity_bytes) {
  if (out == nullptr || capacity_bytes < kQ16DecimalMaxBytes) return 0;
  std::size_t n = 0;
  const bool negative = value_q16 < 0;
  // Magnitude in 32 bits: |INT32_MIN| = 2^31 fits.
  const uint32_t magnitude =
      negative ? 0U - static_cast<uint32_t>(value_q16) : static_cast<uint32_t>(value_q16);
  if (negative) out[n++] = '-';
  // The integer part, at most 32768: five digits, written without its leading zeros (one
  // digit at least).
  uint32_t integer = magnitude >> 16U;
  char digits[5];
  for (int k = 4; k >= 0; --k) {
    digits[k] = static_cast<char>('0' + integer % 10U);
    integer /= 10U;
  }
  std::size_t first = 0;
  while (first < 4 && digits[first] == '0') ++first;
  for (std::size_t k = first; k < 5; ++k) out[n++] = digits[k];
  out[n++] = '.';
  // frac / 2^16 = frac * 5^16 / 10^16: exactly 16 decimal digits.
  uint64_t frac = uint64_t{magnitude & 0xffffU} * 152587890625ULL;
  char frac_digits[16];
  for (int k = 15; k >= 0; --k) {
    frac_digits[k] = static_cast<char>('0' + frac % 10U);
    frac /= 10U;
  }
  std::size_t last = 16;
  while (last > 1 && frac_digits[last - 1] == '0') --last;
  for (std::size_t k = 0; k < last; ++k) out[n++] = frac_digits[k];
  return n;
}

}  // namespace mdptrack::fixed
