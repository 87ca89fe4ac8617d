#include "guide/protocol.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <ios>
#include <istream>
#include <limits>
#include <system_error>

#include "mdptrack/fixed/decimal.hpp"

namespace mdptrack::guide {
namespace {

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

bool IsDigit(char c) { return c >= '0' && c <= '9'; }

char Lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

bool IsNonFiniteSpelling(std::string_view s) {
  if (!s.empty() && (s.front() == '+' || s.front() == '-')) s.remove_prefix(1);
  std::string low;
  for (const char c : s) low.push_back(Lower(c));
  return low == "nan" || low == "inf" || low == "infinity" || low.rfind("nan(", 0) == 0;
}

constexpr size_t kMaxFields = 9;
constexpr std::array<const char*, kMaxFields> kFieldNames = {
    "t", "obs_x", "obs_y", "uav_x", "uav_y", "uav_heading", "wind_x", "wind_y", "obs_sigma"};

}  // namespace

std::optional<double> ParseNumber(std::string_view s, bool* not_finite, bool* overflow) {
  if (not_finite) *not_finite = false;
  if (overflow) *overflow = false;
  if (IsNonFiniteSpelling(s)) {
    if (not_finite) *not_finite = true;
    return std::nullopt;
  }
  // Validate the grammar before handing the text to from_chars.
  size_t i = 0;
  const size_t n = s.size();
  std::string_view body = s;
  if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
  if (i < n && s[0] == '+') body = s.substr(1);
  size_t int_digits = 0;
  while (i < n && IsDigit(s[i])) ++i, ++int_digits;
  size_t frac_digits = 0;
  if (i < n && s[i] == '.') {
    ++i;
    while (i < n && IsDigit(s[i])) ++i, ++frac_digits;
  }
  if (int_digits + frac_digits == 0) return std::nullopt;
  // The decimal exponent of the leading significant digit, roughly (saturating): its sign
  // tells an overflow from an underflow when from_chars reports either as out of range.
  const size_t mantissa_start = (s[0] == '+' || s[0] == '-') ? 1 : 0;
  int64_t magnitude = 0;
  {
    size_t k = mantissa_start;
    while (k < mantissa_start + int_digits && s[k] == '0') ++k;
    magnitude = static_cast<int64_t>(mantissa_start + int_digits - k);
    if (magnitude == 0 && frac_digits > 0) {
      size_t z = mantissa_start + int_digits + 1;
      while (z < mantissa_start + int_digits + 1 + frac_digits && s[z] == '0') ++z;
      magnitude = -static_cast<int64_t>(z - (mantissa_start + int_digits + 1));
    }
  }
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool exp_negative = false;
    if (i < n && (s[i] == '+' || s[i] == '-')) exp_negative = s[i++] == '-';
    size_t exp_digits = 0;
    int64_t exp_value = 0;
    for (; i < n && IsDigit(s[i]); ++i, ++exp_digits) {
      if (exp_value < 100000) exp_value = exp_value * 10 + (s[i] - '0');
    }
    if (exp_digits == 0) return std::nullopt;
    magnitude += exp_negative ? -exp_value : exp_value;
  }
  if (i != n) return std::nullopt;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(body.data(), body.data() + body.size(), v);
  if (ec == std::errc::result_out_of_range && magnitude <= 0) {
    // Below the smallest double: it rounds to 0 at every scale of the protocol, but keeps its
    // sign, so that a tiny negative time or sigma is refused as the firmware refuses it.
    return s[0] == '-' ? -std::numeric_limits<double>::denorm_min()
                       : std::numeric_limits<double>::denorm_min();
  }
  if (ec == std::errc::result_out_of_range) {
    if (overflow) *overflow = true;
    return std::nullopt;
  }
  if (ec != std::errc() || ptr != body.data() + body.size()) return std::nullopt;
  if (!std::isfinite(v)) {
    if (not_finite) *not_finite = true;
    return std::nullopt;
  }
  return v;
}

ParseResult ParseGuideLine(std::string_view text) {
  ParseResult r;
  if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
  if (Trim(text).empty()) {
    r.reason = "empty_line";
    return r;
  }
  std::array<std::string_view, kMaxFields> f{};
  size_t count = 0;
  std::string_view rest = text;
  while (true) {
    const size_t comma = rest.find(',');
    if (count < f.size()) f[count] = Trim(rest.substr(0, comma));
    ++count;
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  // t first, so that every later error can echo it.
  bool not_finite = false;
  bool overflow = false;
  const std::optional<double> t = ParseNumber(f[0], &not_finite, &overflow);
  const bool t_ok = t && *t >= 0.0 && *t <= kMaxTimeS;
  if (t_ok) r.t_echo = std::string(f[0]);
  if (count != 6 && count != 8 && count != 9) {
    r.reason = "field_count";
    return r;
  }
  GuideLine line;
  double* targets[kMaxFields] = {&line.t_s,        &line.obs_x_m,    &line.obs_y_m,
                                 &line.uav_x_m,    &line.uav_y_m,    &line.uav_heading_rad,
                                 &line.wind_x_m_s, &line.wind_y_m_s, &line.obs_sigma_m};
  // Pairs that are given both or neither: the observation (1, 2) and the wind (6, 7).
  const bool obs_empty = f[1].empty() && f[2].empty();
  const bool wind_empty = count < 8 || (f[6].empty() && f[7].empty());
  for (size_t i = 0; i < count; ++i) {
    if ((i == 1 || i == 2) && obs_empty) continue;
    if ((i == 6 || i == 7) && wind_empty) continue;
    if (i == 8 && f[8].empty()) continue;  // unknown sigma
    const std::string field = kFieldNames[i];
    if ((i == 1 || i == 2) && f[i].empty()) {
      r.reason = "half_observation";
      return r;
    }
    if ((i == 6 || i == 7) && f[i].empty()) {
      r.reason = "half_wind";
      return r;
    }
    const std::optional<double> v = ParseNumber(f[i], &not_finite, &overflow);
    if (!v) {
      r.reason = (not_finite ? "not_finite:"
                  : overflow ? "out_of_range:"
                             : "not_a_number:") +
                 field;
      return r;
    }
    const double lim = i == 0               ? kMaxTimeS
                       : i == 5             ? kMaxHeadingRad
                       : (i == 6 || i == 7) ? kMaxWindMS
                       : i == 8             ? kMaxObsSigmaM
                                            : kMaxPositionM;
    const double lo = (i == 0 || i == 8) ? 0.0 : -lim;
    if (*v < lo || *v > lim) {
      r.reason = "out_of_range:" + field;
      return r;
    }
    *targets[i] = *v;
  }
  line.has_obs = !obs_empty;
  line.has_wind = !wind_empty;
  line.t_text = std::string(f[0]);
  r.line = std::move(line);
  return r;
}

std::string FormatAnswer(std::string_view t_text, int32_t heading_change_q16) {
  std::array<char, fixed::kQ16DecimalMaxBytes> buf{};
  const size_t n = fixed::FormatQ16Decimal(heading_change_q16, buf.data(), buf.size());
  std::string out(t_text);
  out.push_back(',');
  out.append(buf.data(), n);
  return out;
}

std::string FormatError(std::string_view t_echo, std::string_view reason) {
  std::string out(t_echo);
  out.append(",error,");
  out.append(reason);
  return out;
}

bool ReadBoundedLine(std::istream& in, std::string& out, size_t max_bytes, bool* too_long) {
  out.clear();
  if (too_long) *too_long = false;
  bool any = false;
  std::streambuf* sb = in.rdbuf();
  // Bound: one iteration per input byte; the stored part is capped at max_bytes.
  while (true) {
    int c = 0;
    try {
      c = sb->sbumpc();
    } catch (const std::ios_base::failure&) {
      // libstdc++'s filebuf throws on a read(2) error (EISDIR, EIO) whatever the stream's
      // exception mask: a stream that cannot be read is a bad stream, not a crash.
      in.setstate(std::ios::badbit);
      return false;
    }
    if (c == std::char_traits<char>::eof()) {
      in.setstate(std::ios::eofbit);
      return any;
    }
    any = true;
    if (c == '\n') return true;
    if (out.size() < max_bytes) {
      out.push_back(static_cast<char>(c));
    } else if (too_long) {
      *too_long = true;
    }
  }
}

}  // namespace mdptrack::guide
