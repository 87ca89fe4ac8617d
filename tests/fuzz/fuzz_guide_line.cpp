// libFuzzer target, differential: one guide protocol line through the host parser
// (host_tools/guide/protocol, doubles) and the firmware parser (firmware/apps/guide/
// guide_protocol, exact decimals in integers), both built for the host. They must agree on
// every line: the same reply for a refused line (reason, field and echoed t, byte for byte),
// acceptance of the same lines, and for an accepted line the same values: the firmware's
// integer (ns, mm, rad Q16, mm/s) is the nearest to the host's double at that scale.
//
// Tolerances, both from the host's double alone (the firmware reads the decimal exactly):
//   - a value: |firmware - host * scale| <= 0.5 + |host * scale| * 2^-51, i.e. the firmware's
//     rounding of the exact decimal and the host's double differ by no more than the double's
//     own rounding (2^-53 relative for the parse, 2^-53 for the product, doubled for margin);
//     so they agree except for a decimal within that of a rounding tie;
//   - a range limit: the two may disagree on acceptance only when the host's double is within
//     that relative distance of the field's limit (a decimal a hair above 1e7 may round onto
//     it).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "guide/protocol.hpp"
#include "guide_protocol.hpp"

namespace guide = mdptrack::guide;
namespace fw = mdptrack::guide_fw;

namespace {

constexpr double kRelative = 0x1p-51;

std::string FwReason(const fw::ParsedLine& p) {
  std::string r = fw::ErrorName(p.error);
  if (p.error == fw::LineError::kNotANumber || p.error == fw::LineError::kNotFinite ||
      p.error == fw::LineError::kOutOfRange) {
    r += ":";
    r += fw::FieldName(p.field);
  }
  return r;
}

std::string FwEcho(const fw::ParsedLine& p) {
  return p.t_valid ? std::string(p.t_text, p.t_length) : std::string("-1");
}

// The firmware's integer is a nearest rounding of a value within the double's error.
bool Near(int64_t fw_value, double host_value, double scale) {
  const double scaled = host_value * scale;
  return std::fabs(static_cast<double>(fw_value) - scaled) <= 0.5 + std::fabs(scaled) * kRelative;
}

// The limits of the fields, in the host's units (protocol.hpp), by field index.
double LimitOf(size_t field) {
  switch (field) {
    case 0:
      return guide::kMaxTimeS;
    case 5:
      return guide::kMaxHeadingRad;
    case 6:
    case 7:
      return guide::kMaxWindMS;
    case 8:
      return guide::kMaxObsSigmaM;
    default:
      return guide::kMaxPositionM;
  }
}

size_t FieldIndex(std::string_view name) {
  constexpr const char* kNames[] = {"t",           "obs_x",  "obs_y",  "uav_x",    "uav_y",
                                    "uav_heading", "wind_x", "wind_y", "obs_sigma"};
  for (size_t i = 0; i < 9; ++i) {
    if (name == kNames[i]) return i;
  }
  return 9;
}

// The host's double of field `i` of an accepted line.
double HostValue(const guide::GuideLine& g, size_t i) {
  const double v[] = {g.t_s,        g.obs_x_m,    g.obs_y_m,
                      g.uav_x_m,    g.uav_y_m,    g.uav_heading_rad,
                      g.wind_x_m_s, g.wind_y_m_s, g.obs_sigma_m};
  return v[i];
}

// One side accepted a line the other refused as out of range: only at a limit, where the
// accepting side's double equals (within its rounding) the field's limit.
bool AtALimit(const guide::GuideLine& g, std::string_view reason) {
  constexpr std::string_view kPrefix = "out_of_range:";
  if (reason.substr(0, kPrefix.size()) != kPrefix) return false;
  const size_t i = FieldIndex(reason.substr(kPrefix.size()));
  if (i > 8) return false;
  const double lim = LimitOf(i);
  return std::fabs(std::fabs(HostValue(g, i)) - lim) <= lim * kRelative;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // The readers cut lines at '\n' and at kMaxLineBytes before either parser sees them.
  if (size > guide::kMaxLineBytes) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (text.find('\n') != std::string_view::npos) return 0;
  const guide::ParseResult h = guide::ParseGuideLine(text);
  const fw::ParsedLine p = fw::ParseLine(text.data(), text.size());
  const std::string fw_reason = FwReason(p);
  if (!h.line) {
    if (p.error == fw::LineError::kNone) {
      // The host refused what the firmware accepts: only a hair outside a limit... which the
      // host cannot see (its double is inside): never.
      __builtin_trap();
    }
    if (h.reason != fw_reason || h.t_echo != FwEcho(p)) __builtin_trap();
    return 0;
  }
  const guide::GuideLine& g = *h.line;
  if (p.error != fw::LineError::kNone) {
    if (!AtALimit(g, fw_reason)) __builtin_trap();
    return 0;
  }
  if (g.t_text != FwEcho(p) || g.has_obs != p.has_obs || g.has_wind != p.has_wind) {
    __builtin_trap();
  }
  if (!Near(p.t_ns, g.t_s, 1e9) || !Near(p.obs_x_mm, g.obs_x_m, 1e3) ||
      !Near(p.obs_y_mm, g.obs_y_m, 1e3) || !Near(p.uav_x_mm, g.uav_x_m, 1e3) ||
      !Near(p.uav_y_mm, g.uav_y_m, 1e3) || !Near(p.uav_heading_q16, g.uav_heading_rad, 65536.0) ||
      !Near(p.wind_x_mm_s, g.wind_x_m_s, 1e3) || !Near(p.wind_y_mm_s, g.wind_y_m_s, 1e3) ||
      !Near(p.obs_sigma_mm, g.obs_sigma_m, 1e3)) {
    __builtin_trap();
  }
  return 0;
}
