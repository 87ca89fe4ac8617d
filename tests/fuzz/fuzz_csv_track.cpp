// libFuzzer target: the simulator's CSV track reader (sim/scenario) on arbitrary text. A track
// either parses into finite samples at the stated step or is refused with the line that failed.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const mdptrack::sim::CsvTrackResult r = mdptrack::sim::ParseCsvTrack(text, "csv:fuzz.csv");
  if (r.scenario) {
    if (!r.error.empty() || r.scenario->track.size() < 2) __builtin_trap();
    for (const auto& sample : r.scenario->track) {
      if (!std::isfinite(sample.position_m.x) || !std::isfinite(sample.position_m.y) ||
          !std::isfinite(sample.velocity_m_s.x) || !std::isfinite(sample.velocity_m_s.y) ||
          std::abs(sample.position_m.x) > 1e7 || std::abs(sample.position_m.y) > 1e7) {
        __builtin_trap();
      }
    }
  } else if (r.error.empty()) {
    __builtin_trap();
  }
  return 0;
}
