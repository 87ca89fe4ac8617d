#include "guide_protocol.hpp"

#include "mdptrack/estimate/observation.hpp"

namespace mdptrack::guide_fw {
namespace {

constexpr std::size_t kFieldCount = 9;  // The most fields a line has (6, 8 or 9).
constexpr std::uint64_t kMaxMantissa = 1000000000000000000ULL;  // 10^18: 19 digits fit below.
// |decimal exponent| beyond which a non-zero mantissa (< 10^19) is certainly out of every
// range (above) or rounds to 0 at every scale used here (below, scale <= 10^9).
constexpr std::int32_t kExponentCap = 64;

bool IsDigit(char c) { return c >= '0' && c <= '9'; }
bool IsBlank(char c) { return c == ' ' || c == '\t'; }
char Lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

struct Span {
  const char* data;
  std::size_t length;
};

Span Trim(Span s) {
  while (s.length > 0 && IsBlank(s.data[0])) {
    ++s.data;
    --s.length;
  }
  while (s.length > 0 && IsBlank(s.data[s.length - 1])) --s.length;
  return s;
}

// Case-insensitive equality of s[0, n) with the lower-case literal `word`.
bool EqualsLower(const char* s, std::size_t n, const char* word) {
  std::size_t i = 0;
  for (; i < n; ++i) {
    if (word[i] == '\0' || Lower(s[i]) != word[i]) return false;
  }
  return word[i] == '\0';
}

bool IsNonFiniteSpelling(const char* s, std::size_t n) {
  if (n > 0 && (s[0] == '+' || s[0] == '-')) {
    ++s;
    --n;
  }
  if (EqualsLower(s, n, "nan") || EqualsLower(s, n, "inf") || EqualsLower(s, n, "infinity")) {
    return true;
  }
  return n >= 4 && EqualsLower(s, 4, "nan(");
}

// An exact decimal: (-1)^negative * mantissa * 10^exponent.
struct Decimal {
  bool negative = false;
  std::uint64_t mantissa = 0;
  std::int32_t exponent = 0;
};

// The grammar of host_tools/guide/protocol.hpp: [+|-] digits [. digits] | [+|-] . digits,
// then optionally (e|E) [+|-] digits.
bool ParseDecimal(const char* s, std::size_t n, Decimal* out) {
  std::size_t i = 0;
  Decimal d;
  if (i < n && (s[i] == '+' || s[i] == '-')) {
    d.negative = s[i] == '-';
    ++i;
  }
  std::size_t digits = 0;
  std::int32_t exponent = 0;  // Bounded by +-n (one step per input byte).
  for (; i < n && IsDigit(s[i]); ++i, ++digits) {
    if (d.mantissa < kMaxMantissa) {
      d.mantissa = d.mantissa * 10U + static_cast<std::uint64_t>(s[i] - '0');
    } else {
      ++exponent;  // A dropped integer digit still scales the value.
    }
  }
  if (i < n && s[i] == '.') {
    ++i;
    for (; i < n && IsDigit(s[i]); ++i, ++digits) {
      if (d.mantissa < kMaxMantissa) {
        d.mantissa = d.mantissa * 10U + static_cast<std::uint64_t>(s[i] - '0');
        --exponent;
      }
    }
  }
  if (digits == 0) return false;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool exp_negative = false;
    if (i < n && (s[i] == '+' || s[i] == '-')) {
      exp_negative = s[i] == '-';
      ++i;
    }
    std::size_t exp_digits = 0;
    std::int32_t exp_value = 0;
    for (; i < n && IsDigit(s[i]); ++i, ++exp_digits) {
      if (exp_value < 100000) exp_value = exp_value * 10 + (s[i] - '0');  // Saturates early.
    }
    if (exp_digits == 0) return false;
    exponent += exp_negative ? -exp_value : exp_value;
  }
  if (i != n) return false;
  d.exponent = exponent;
  *out = d;
  return true;
}

// A 128-bit unsigned value in four 32-bit limbs, least significant first.
struct Wide {
  std::uint32_t limb[4] = {0, 0, 0, 0};
};

Wide FromU64(std::uint64_t v) {
  Wide w;
  w.limb[0] = static_cast<std::uint32_t>(v);
  w.limb[1] = static_cast<std::uint32_t>(v >> 32U);
  return w;
}

// w *= factor; false when the product leaves 128 bits.
bool MulSmall(Wide* w, std::uint32_t factor) {
  std::uint64_t carry = 0;
  for (std::uint32_t& limb : w->limb) {
    const std::uint64_t p = std::uint64_t{limb} * factor + carry;
    limb = static_cast<std::uint32_t>(p);
    carry = p >> 32U;
  }
  return carry == 0;
}

// w /= 10; returns the remainder.
std::uint32_t DivTen(Wide* w) {
  std::uint64_t rem = 0;
  for (int k = 3; k >= 0; --k) {
    const std::uint64_t cur = (rem << 32U) | w->limb[k];
    w->limb[k] = static_cast<std::uint32_t>(cur / 10U);
    rem = cur % 10U;
  }
  return static_cast<std::uint32_t>(rem);
}

bool FitsU64(const Wide& w) { return w.limb[2] == 0 && w.limb[3] == 0; }
std::uint64_t ToU64(const Wide& w) {
  return (std::uint64_t{w.limb[1]} << 32U) | std::uint64_t{w.limb[0]};
}

// round(|d| * scale), ties away from zero; *exceeds = exact |d| * scale > limit.
bool ScaleMagnitude(const Decimal& d, std::uint32_t scale, std::uint64_t limit,
                    std::uint64_t* rounded, bool* exceeds) {
  *exceeds = false;
  if (d.mantissa == 0) {
    *rounded = 0;
    return true;
  }
  if (d.exponent > kExponentCap) {
    *exceeds = true;
    return true;
  }
  Wide w = FromU64(d.mantissa);
  if (!MulSmall(&w, scale)) {
    *exceeds = true;
    return true;
  }
  bool inexact = false;
  std::uint32_t last_remainder = 0;
  if (d.exponent >= 0) {
    for (std::int32_t k = 0; k < d.exponent; ++k) {  // <= kExponentCap steps.
      if (!MulSmall(&w, 10U) || !FitsU64(w)) {
        *exceeds = true;
        return true;
      }
    }
  } else {
    const std::int32_t steps = d.exponent < -kExponentCap ? kExponentCap : -d.exponent;
    for (std::int32_t k = 0; k < steps; ++k) {  // <= kExponentCap steps.
      last_remainder = DivTen(&w);
      if (last_remainder != 0) inexact = true;
    }
    if (d.exponent < -kExponentCap) inexact = true;  // Anything left is far below 1 unit.
  }
  if (!FitsU64(w)) {
    *exceeds = true;
    return true;
  }
  const std::uint64_t floor = ToU64(w);
  *exceeds = floor > limit || (floor == limit && inexact);
  // The most significant dropped digit decides: >= 5 rounds the magnitude up (ties away).
  *rounded = floor + (last_remainder >= 5U ? 1U : 0U);
  return true;
}

struct FieldResult {
  NumberStatus status;
  std::int64_t value;
};

FieldResult ConvertField(Span s, std::uint32_t scale, std::uint64_t limit, bool non_negative) {
  if (IsNonFiniteSpelling(s.data, s.length)) return {NumberStatus::kNotFinite, 0};
  Decimal d;
  if (!ParseDecimal(s.data, s.length, &d)) return {NumberStatus::kNotANumber, 0};
  std::uint64_t magnitude = 0;
  bool exceeds = false;
  static_cast<void>(ScaleMagnitude(d, scale, limit, &magnitude, &exceeds));
  if (exceeds) return {NumberStatus::kOutOfRange, 0};
  if (non_negative && d.negative && d.mantissa != 0) return {NumberStatus::kOutOfRange, 0};
  // limit < 2^63 for every field, and magnitude <= limit + 1.
  const auto signed_magnitude = static_cast<std::int64_t>(magnitude);
  return {NumberStatus::kOk, d.negative ? -signed_magnitude : signed_magnitude};
}

constexpr std::uint64_t kMaxTimeNs = 1000000000ULL * 1000000000ULL;  // 1e9 s.
constexpr std::uint64_t kMaxHeadingQ16 = 10000ULL * 65536ULL;        // 1e4 rad.
constexpr std::uint64_t kMaxWindMmS = 100000ULL;       // 100 m/s, the Tracker's limit.
constexpr std::uint64_t kMaxObsSigmaMm = 10000000ULL;  // 1e4 m.

}  // namespace

NumberStatus ParseScaled(const char* text, std::size_t length_bytes, std::uint32_t scale,
                         std::uint64_t limit, std::int64_t* out) {
  if (text == nullptr || out == nullptr) return NumberStatus::kNotANumber;
  const FieldResult r = ConvertField({text, length_bytes}, scale, limit, false);
  if (r.status == NumberStatus::kOk) *out = r.value;
  return r.status;
}

ParsedLine ParseLine(const char* text, std::size_t length_bytes) {
  ParsedLine line;
  if (text == nullptr) length_bytes = 0;
  if (length_bytes > 0 && text[length_bytes - 1] == '\r') --length_bytes;
  if (length_bytes > kMaxLineBytes) {
    line.error = LineError::kLineTooLong;
    return line;
  }
  if (Trim({text, length_bytes}).length == 0) {
    line.error = LineError::kEmptyLine;
    return line;
  }
  Span fields[kFieldCount] = {};
  std::size_t count = 0;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= length_bytes; ++i) {  // <= kMaxLineBytes + 1 steps.
    if (i == length_bytes || text[i] == ',') {
      if (count < kFieldCount) fields[count] = Trim({text + start, i - start});
      ++count;
      start = i + 1;
    }
  }
  // t first, so that every later error can echo it.
  const FieldResult t = ConvertField(fields[0], 1000000000U, kMaxTimeNs, true);
  if (t.status == NumberStatus::kOk) {
    line.t_valid = true;
    line.t_text = fields[0].data;
    line.t_length = fields[0].length;
    line.t_ns = t.value;
  }
  if (count != 6 && count != 8 && count != 9) {
    line.error = LineError::kFieldCount;
    return line;
  }
  // Pairs given both or neither: the observation (1, 2) and the wind (6, 7).
  const bool dropout = fields[1].length == 0 && fields[2].length == 0;
  const bool still_air = count < 8 || (fields[6].length == 0 && fields[7].length == 0);
  std::int64_t values[kFieldCount] = {};
  for (std::size_t i = 0; i < count; ++i) {  // <= kFieldCount steps.
    const bool is_obs = i == 1 || i == 2;
    const bool is_wind = i == 6 || i == 7;
    if ((is_obs && dropout) || (is_wind && still_air)) continue;
    if (i == 8 && fields[i].length == 0) continue;  // Unknown sigma.
    if (is_obs && fields[i].length == 0) {
      line.error = LineError::kHalfObservation;
      return line;
    }
    if (is_wind && fields[i].length == 0) {
      line.error = LineError::kHalfWind;
      return line;
    }
    const FieldResult r =
        i == 0    ? t
        : i == 5  ? ConvertField(fields[i], 65536U, kMaxHeadingQ16, false)
        : is_wind ? ConvertField(fields[i], 1000U, kMaxWindMmS, false)
        : i == 8
            ? ConvertField(fields[i], 1000U, kMaxObsSigmaMm, true)
            : ConvertField(fields[i], 1000U, static_cast<std::uint64_t>(kMaxPositionMm), false);
    if (r.status != NumberStatus::kOk) {
      line.field = static_cast<Field>(i);
      line.error = r.status == NumberStatus::kNotFinite    ? LineError::kNotFinite
                   : r.status == NumberStatus::kOutOfRange ? LineError::kOutOfRange
                                                           : LineError::kNotANumber;
      return line;
    }
    values[i] = r.value;
  }
  // Every value but the positions is within int32 by the limits above (the rounded magnitude
  // is at most the limit: a value just above a limit that rounds onto it is refused).
  line.has_obs = !dropout;
  line.obs_x_mm = values[1];
  line.obs_y_mm = values[2];
  line.uav_x_mm = values[3];
  line.uav_y_mm = values[4];
  line.uav_heading_q16 = static_cast<std::int32_t>(values[5]);
  line.has_wind = !still_air;
  line.wind_x_mm_s = static_cast<std::int32_t>(values[6]);
  line.wind_y_mm_s = static_cast<std::int32_t>(values[7]);
  line.obs_sigma_mm = static_cast<std::int32_t>(values[8]);
  return line;
}

namespace {

std::int64_t LocalOrigin(std::int64_t uav_mm) {
  const std::int64_t magnitude = uav_mm < 0 ? -uav_mm : uav_mm;  // <= kMaxPositionMm.
  const std::int64_t steps = (magnitude + kOriginStepMm / 2) / kOriginStepMm;
  return (uav_mm < 0 ? -steps : steps) * kOriginStepMm;
}

}  // namespace

bool ToLocal(LocalFrame* frame, ParsedLine* line, LocalPositions* out) {
  if (!frame->fixed) {
    frame->fixed = true;
    frame->origin_x_mm = LocalOrigin(line->uav_x_mm);
    frame->origin_y_mm = LocalOrigin(line->uav_y_mm);
  }
  const std::int64_t position_mm[4] = {line->obs_x_mm, line->obs_y_mm, line->uav_x_mm,
                                       line->uav_y_mm};
  const std::int64_t origin_mm[4] = {frame->origin_x_mm, frame->origin_y_mm, frame->origin_x_mm,
                                     frame->origin_y_mm};
  std::int32_t* const targets[4] = {&out->obs_x_mm, &out->obs_y_mm, &out->uav_x_mm, &out->uav_y_mm};
  constexpr std::int64_t kLimit = mdptrack::estimate::kMaxObservationMm;
  *out = LocalPositions{};
  for (int k = 0; k < 4; ++k) {  // In field order: the first bad field is reported.
    if (k < 2 && !line->has_obs) continue;
    const std::int64_t d = position_mm[k] - origin_mm[k];  // Both within +-kMaxPositionMm.
    if (d < -kLimit || d > kLimit) {
      line->error = LineError::kOutOfRange;
      line->field = static_cast<Field>(static_cast<int>(Field::kObsX) + k);
      return false;
    }
    *targets[k] = static_cast<std::int32_t>(d);
  }
  return true;
}

const char* FieldName(Field field) {
  switch (field) {
    case Field::kT:
      return "t";
    case Field::kObsX:
      return "obs_x";
    case Field::kObsY:
      return "obs_y";
    case Field::kUavX:
      return "uav_x";
    case Field::kUavY:
      return "uav_y";
    case Field::kUavHeading:
      return "uav_heading";
    case Field::kWindX:
      return "wind_x";
    case Field::kWindY:
      return "wind_y";
    case Field::kObsSigma:
      return "obs_sigma";
  }
  return "?";
}

const char* ErrorName(LineError error) {
  switch (error) {
    case LineError::kNone:
      return "";
    case LineError::kEmptyLine:
      return "empty_line";
    case LineError::kLineTooLong:
      return "line_too_long";
    case LineError::kFieldCount:
      return "field_count";
    case LineError::kHalfObservation:
      return "half_observation";
    case LineError::kHalfWind:
      return "half_wind";
    case LineError::kTimeNotIncreasing:
      return "time_not_increasing";
    case LineError::kNotANumber:
      return "not_a_number";
    case LineError::kNotFinite:
      return "not_finite";
    case LineError::kOutOfRange:
      return "out_of_range";
  }
  return "?";
}

}  // namespace mdptrack::guide_fw
