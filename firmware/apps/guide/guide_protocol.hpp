#pragma once
/// The `mdptrack guide` line protocol in integers, for the guide firmware (and its host
/// tests): the grammar of host_tools/guide/protocol.hpp, parsed without floating point.
///
/// Input `t,obs_x,obs_y,uav_x,uav_y,uav_heading[,wind_x,wind_y[,obs_sigma]]` (s, m, m, m, m,
/// rad, m/s, m/s, m): 6, 8 or 9 fields. Each number is read as
/// an exact decimal (sign, up to 19 significant digits, exponent; later digits are dropped,
/// i.e. truncated) and converted to the firmware's integer units, rounded to nearest with
/// ties away from zero:
///   t            -> nanoseconds (int64), range [0, 1e9] s;
///   obs_*, uav_* -> millimetres (int64), range [-1e7, 1e7] m (the caller then makes them
///                   relative to the stream's local origin: LocalOrigin, OffsetMm);
///   uav_heading  -> rad Q16 (int32), range [-1e4, 1e4] rad;
///   wind_*       -> mm/s (int32), range [-100, 100] m/s, both or neither empty (still air);
///   obs_sigma    -> mm (int32), range [0, 1e4] m, empty or 0: unknown.
/// Range checks are on the exact decimal value, as the host checks its double.
/// Error reasons are the host's: empty_line, line_too_long, field_count, half_observation,
/// half_wind,
/// time_not_increasing (checked by the caller), not_a_number:<f>, not_finite:<f>,
/// out_of_range:<f>. Freestanding: no heap, no float, every loop bounded by the line length.

#include <cstddef>
#include <cstdint>

namespace mdptrack::guide_fw {

/// Longest accepted line, bytes before the '\n' (the host's kMaxLineBytes).
inline constexpr std::size_t kMaxLineBytes = 1024;

/// The fields of a line, in order.
enum class Field : std::uint8_t {
  kT = 0,
  kObsX,
  kObsY,
  kUavX,
  kUavY,
  kUavHeading,
  kWindX,
  kWindY,
  kObsSigma
};

/// Why a line was refused (kNone: accepted).
enum class LineError : std::uint8_t {
  kNone = 0,
  kEmptyLine,
  kLineTooLong,
  kFieldCount,
  kHalfObservation,
  kHalfWind,
  kTimeNotIncreasing,
  kNotANumber,  ///< with `field`
  kNotFinite,   ///< with `field`
  kOutOfRange,  ///< with `field`
};

/// A parsed line. On an error only `error`, `field`, `t_valid` and the t text are set.
struct ParsedLine {
  LineError error = LineError::kNone;
  Field field = Field::kT;       ///< The offending field of kNotANumber/kNotFinite/kOutOfRange.
  bool t_valid = false;          ///< t parsed and in range: echo t_text (else echo -1).
  const char* t_text = nullptr;  ///< The trimmed t field, inside the caller's buffer.
  std::size_t t_length = 0;
  std::int64_t t_ns = 0;      ///< t in nanoseconds (rounded).
  bool has_obs = false;       ///< false: both observation fields were empty (a dropout).
  std::int64_t obs_x_mm = 0;  ///< World frame, |v| <= kMaxPositionMm.
  std::int64_t obs_y_mm = 0;
  std::int64_t uav_x_mm = 0;
  std::int64_t uav_y_mm = 0;
  std::int32_t uav_heading_q16 = 0;  ///< rad Q16.16, not wrapped.
  bool has_wind = false;             ///< false: still air (no wind columns, or both empty).
  std::int32_t wind_x_mm_s = 0;
  std::int32_t wind_y_mm_s = 0;
  std::int32_t obs_sigma_mm = 0;  ///< 0: unknown.
};

/// The largest |position| a line may carry, mm (1e7 m, the host's kMaxPositionM).
inline constexpr std::int64_t kMaxPositionMm = 10000000000LL;
/// The local origin's grid, mm (100 km, the host's kOriginStepMm).
inline constexpr std::int64_t kOriginStepMm = 100000000LL;

/// The stream's local origin (host_tools/guide/README.md, "Local origin"): fixed per axis by
/// the first accepted line's uav position, the nearest multiple of kOriginStepMm (ties away
/// from zero).
struct LocalFrame {
  bool fixed = false;
  std::int64_t origin_x_mm = 0;
  std::int64_t origin_y_mm = 0;
};

/// A line's positions relative to the local origin, in the library's range.
struct LocalPositions {
  std::int32_t obs_x_mm = 0;  ///< 0 without an observation.
  std::int32_t obs_y_mm = 0;
  std::int32_t uav_x_mm = 0;
  std::int32_t uav_y_mm = 0;
};

/// For a line that parsed (and passed the caller's time check): fixes the origin on the first
/// such line, then writes the positions less the origin to *out. A difference beyond
/// estimate::kMaxObservationMm (the library's range, 1e6 m) makes the line kOutOfRange with
/// its first such field (obs_x, obs_y, uav_x, uav_y) and returns false.
[[nodiscard]] bool ToLocal(LocalFrame* frame, ParsedLine* line, LocalPositions* out);

/// Parses one line of `length_bytes` bytes (no '\n'; a trailing '\r' is ignored). Stateless:
/// time_not_increasing is the caller's check. `text` may be nullptr only with length 0.
[[nodiscard]] ParsedLine ParseLine(const char* text, std::size_t length_bytes);

/// Outcome of converting one number.
enum class NumberStatus : std::uint8_t { kOk = 0, kNotANumber, kNotFinite, kOutOfRange };

/// Converts the number text (already trimmed) to round(value * scale) with ties away from
/// zero, refusing values whose exact magnitude exceeds `limit` units of 1/scale (e.g. scale
/// 1000, limit 1e10: |value| <= 1e7). `*out` is set on kOk only.
[[nodiscard]] NumberStatus ParseScaled(const char* text, std::size_t length_bytes,
                                       std::uint32_t scale, std::uint64_t limit, std::int64_t* out);

/// The short name of a field ("t", "obs_x", ...).
[[nodiscard]] const char* FieldName(Field field);

/// The reason text of an error without its field ("not_a_number", ...); "" for kNone.
[[nodiscard]] const char* ErrorName(LineError error);

}  // namespace mdptrack::guide_fw
