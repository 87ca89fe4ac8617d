// Instructions per call over a run of measured calls, for the benchmarks' `_insn_mean` and
// `_insn_max` keys (QEMU -icount: see platform::InsnCounterStart).
#pragma once

#include <cstdint>

#include "mdptrack/platform/platform.hpp"

namespace mdptrack::bench {

/// Count, sum and maximum of the instructions of measured calls.
class InsnStats {
 public:
  /// Runs `call()` between InsnCounterStart and InsnCounterElapsed, adds its instructions and
  /// returns what `call` returned.
  template <typename Call>
  auto Measure(Call&& call) {
    platform::InsnCounterStart();
    const auto result = call();
    Add(platform::InsnCounterElapsed());
    return result;
  }

  /// Adds one call's instructions.
  void Add(std::uint64_t insn) {
    total_ += insn;
    if (insn > max_) max_ = insn;
    ++count_;
    last_ = insn;
  }

  [[nodiscard]] std::uint32_t count() const { return count_; }
  [[nodiscard]] std::uint64_t max() const { return max_; }
  [[nodiscard]] std::uint64_t last() const { return last_; }
  /// Mean, rounded down; 0 before the first call.
  [[nodiscard]] std::uint64_t mean() const { return count_ == 0U ? 0U : total_ / count_; }
  [[nodiscard]] std::uint64_t total() const { return total_; }

  /// Writes "<prefix>_insn_mean: m" and "<prefix>_insn_max: n" (`mean_key`, `max_key`).
  void Write(const char* mean_key, const char* max_key) const {
    platform::WriteKeyValue(mean_key, static_cast<std::int64_t>(mean()));
    platform::WriteKeyValue(max_key, static_cast<std::int64_t>(max_));
  }

 private:
  std::uint64_t total_ = 0;
  std::uint64_t max_ = 0;
  std::uint64_t last_ = 0;
  std::uint32_t count_ = 0;
};

/// Writes "`key`: p.pp" with p = part / whole in percent (two decimals, rounded down).
inline void WritePercent(const char* key, std::uint32_t part, std::uint32_t whole) {
  platform::WriteKeyValueX100(key, whole == 0U ? 0U : std::uint64_t{part} * 10000U / whole);
}

}  // namespace mdptrack::bench
