#pragma once
/// The `mdptrack guide` line protocol: parsing of input lines and formatting of answers.
/// The firmware guide app implements the same grammar; README.md in this folder is the
/// normative description, this header its implementation.
///
/// Input line (one per decision step, '\n' terminated, an optional '\r' before it ignored):
///   t,obs_x,obs_y,uav_x,uav_y,uav_heading
///   - exactly 6 fields separated by ','; spaces and tabs around a field are ignored;
///   - number := [+|-] digits [. digits] | [+|-] . digits, then optionally (e|E) [+|-] digits
///     (no hex, no inf/nan, no thousands separators);
///   - t in [0, 1e9] s, strictly increasing from accepted line to accepted line;
///   - obs_x, obs_y in [-1e7, 1e7] m, or BOTH empty (no observation, a dropout);
///   - uav_x, uav_y in [-1e7, 1e7] m; uav_heading in [-1e4, 1e4] rad, CCW from +x;
///   - at most kMaxLineBytes bytes before the '\n'.
/// Output line, one per input line, flushed:
///   <t>,<heading_change_rad>        t echoed exactly as given (trimmed), the change in rad as
///                                   the shortest decimal that round-trips a double;
///   <t>,error,<reason>              on a malformed line; <t> is the t field as given when it
///                                   is a valid t, else -1; <reason> is one of
///                                   empty_line, line_too_long, field_count, half_observation,
///                                   time_not_increasing, not_a_number:<field>,
///                                   not_finite:<field>, out_of_range:<field>, where <field> is
///                                   t, obs_x, obs_y, uav_x, uav_y or uav_heading.

#include <cstddef>
#include <istream>
#include <optional>
#include <string>
#include <string_view>

namespace mdptrack::guide {

inline constexpr size_t kMaxLineBytes = 1024;
inline constexpr double kMaxTimeS = 1e9;
inline constexpr double kMaxPositionM = 1e7;
inline constexpr double kMaxHeadingRad = 1e4;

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

/// "<t>,<change>" with the shortest round-trip decimal of the change.
[[nodiscard]] std::string FormatAnswer(std::string_view t_text, double heading_change_rad);

/// "<t>,error,<reason>".
[[nodiscard]] std::string FormatError(std::string_view t_echo, std::string_view reason);

/// Reads one line of at most max_bytes; a longer line is consumed up to its '\n' and
/// reported with *too_long = true (out holds its first max_bytes). Returns false at EOF with
/// nothing read, and false with in.bad() set when the stream cannot be read (e.g. standard
/// input is a folder); never throws.
[[nodiscard]] bool ReadBoundedLine(std::istream& in, std::string& out, size_t max_bytes,
                                   bool* too_long);

}  // namespace mdptrack::guide
