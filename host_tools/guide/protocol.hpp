#pragma once
/// The `mdptrack guide` line protocol: parsing of input lines and formatting of answers.
/// The firmware guide app implements the same grammar; README.md in this folder is the
/// normative description, this header its implementation.
///
/// Input line ('\n' terminated, an optional '\r' before it ignored), at any rate:
///   t,obs_x,obs_y,uav_x,uav_y,uav_heading[,wind_x,wind_y[,obs_sigma]]
///   - 6, 8 or 9 fields separated by ','; spaces and tabs around a field are ignored;
///   - number := [+|-] digits [. digits] | [+|-] . digits, then optionally (e|E) [+|-] digits
///     (no hex, no inf/nan, no thousands separators);
///   - t in [0, 1e9] s, the line's timestamp, strictly increasing from accepted line to
///     accepted line;
///   - obs_x, obs_y in [-1e7, 1e7] m, or BOTH empty (no observation, a dropout);
///   - uav_x, uav_y in [-1e7, 1e7] m; uav_heading in [-1e4, 1e4] rad, CCW from +x (the
///     heading through the air);
///   - positions are also within +-kMaxOffsetM of the stream's local origin (the session's
///     check, session.hpp): out_of_range:<field> beyond it;
///   - wind_x, wind_y in [-100, 100] m/s, the air mass over the ground, world frame, or BOTH
///     empty (still air, as a 6-field line);
///   - obs_sigma in [0, 1e4] m, the observation's 1-sigma per axis; empty or 0: unknown;
///   - at most kMaxLineBytes bytes before the '\n'.
/// Output line, one per input line, flushed:
///   <t>,<heading_change_rad>        t echoed exactly as given (trimmed); the change in rad is
///                                   the exact decimal of its Q16 value
///                                   (fixed::FormatQ16Decimal), as the firmware prints it;
///                                   between decision instants the command in force;
///   <t>,error,<reason>              on a malformed line; <t> is the t field as given when it
///                                   is a valid t, else -1; <reason> is one of
///                                   empty_line, line_too_long, field_count, half_observation,
///                                   half_wind, time_not_increasing, not_a_number:<field>,
///                                   not_finite:<field>, out_of_range:<field>, where <field> is
///                                   t, obs_x, obs_y, uav_x, uav_y, uav_heading, wind_x,
///                                   wind_y or obs_sigma.

#include <cstddef>
#include <cstdint>
#include <istream>
#include <optional>
#include <string>
#include <string_view>

namespace mdptrack::guide {

inline constexpr size_t kMaxLineBytes = 1024;
inline constexpr double kMaxTimeS = 1e9;
inline constexpr double kMaxPositionM = 1e7;
/// The local origin's grid: 100 km, in mm (session.hpp; README.md "Local origin").
inline constexpr int64_t kOriginStepMm = 100000000;
/// A position's largest distance from the local origin: the library's observation range
/// (estimate::kMaxObservationMm, 1e6 m).
inline constexpr double kMaxOffsetM = 1e6;
inline constexpr double kMaxHeadingRad = 1e4;
inline constexpr double kMaxWindMS = 100.0;  ///< The Tracker's own wind limit.
inline constexpr double kMaxObsSigmaM = 1e4;

/// A well-formed input line.
struct GuideLine {
  std::string t_text;  ///< The t field as given, trimmed (echoed in the answer).
  double t_s = 0.0;
  bool has_obs = false;
  double obs_x_m = 0.0;
  double obs_y_m = 0.0;
  double uav_x_m = 0.0;
  double uav_y_m = 0.0;
  double uav_heading_rad = 0.0;
  bool has_wind = false;  ///< Columns 7 and 8 given.
  double wind_x_m_s = 0.0;
  double wind_y_m_s = 0.0;
  double obs_sigma_m = 0.0;  ///< 0: unknown (column 9 empty, 0 or absent).
};

/// Outcome of ParseGuideLine: either a line or an error (reason per the grammar above).
struct ParseResult {
  std::optional<GuideLine> line;
  std::string t_echo = "-1";  ///< The t to echo in an error line.
  std::string reason;         ///< Empty on success.
};

/// Parses one line (without its '\n'; a trailing '\r' is ignored). Stateless: the
/// time_not_increasing check belongs to the session.
[[nodiscard]] ParseResult ParseGuideLine(std::string_view text);

/// Strict number per the grammar; nullopt if the text is not one. Sets *not_finite for
/// nan/inf spellings and *overflow for literals beyond double range.
[[nodiscard]] std::optional<double> ParseNumber(std::string_view text, bool* not_finite,
                                                bool* overflow);

/// "<t>,<change>" with the exact decimal of the change's Q16 value.
[[nodiscard]] std::string FormatAnswer(std::string_view t_text, int32_t heading_change_q16);

/// "<t>,error,<reason>".
[[nodiscard]] std::string FormatError(std::string_view t_echo, std::string_view reason);

/// Reads one line of at most max_bytes; a longer line is consumed up to its '\n' and
/// reported with *too_long = true (out holds its first max_bytes). Returns false at EOF with
/// nothing read, and false with in.bad() set when the stream cannot be read (e.g. standard
/// input is a folder); never throws.
[[nodiscard]] bool ReadBoundedLine(std::istream& in, std::string& out, size_t max_bytes,
                                   bool* too_long);

}  // namespace mdptrack::guide
