// Platform benchmark: the instruction counter's calibration, as `key: value` lines.
// Run with -icount (mdptrack_add_firmware_bench does).
#include <cstdint>

#include "mdptrack/platform/platform.hpp"

namespace platform = mdptrack::platform;

namespace {

std::uint64_t MeasureLoop(std::uint32_t iterations) {
  platform::InsnCounterStart();
  platform::InsnCounterCalibrationLoop(iterations);
  return platform::InsnCounterElapsed();
}

std::int64_t AsSigned(std::uint64_t value) { return static_cast<std::int64_t>(value); }

}  // namespace

int main() {
  constexpr std::uint32_t kIterations = 1000000U;
  const std::uint64_t one = MeasureLoop(1U);
  const std::uint64_t loop = MeasureLoop(kIterations);
  platform::WriteKeyValue("insn_counter_ticks_per_insn_milli",
                          platform::InsnCounterTicksPerInsnMilli());
  platform::WriteKeyValue("insn_counter_calibration_loop_iterations", kIterations);
  platform::WriteKeyValue(
      "insn_counter_calibration_loop_expected_insn",
      AsSigned(std::uint64_t{kIterations} * platform::kCalibrationLoopInsnPerIteration));
  platform::WriteKeyValue("insn_counter_calibration_loop_insn", AsSigned(loop));
  platform::WriteKeyValue("insn_counter_overhead_insn",
                          AsSigned(one) - platform::kCalibrationLoopInsnPerIteration);
  platform::InsnCounterStart();
  const std::uint64_t empty = platform::InsnCounterElapsed();
  platform::WriteKeyValue("insn_counter_empty_measurement_insn", AsSigned(empty));
  return 0;
}
