// libFuzzer target: the `.policy` reader (solve/policy_file) on arbitrary bytes. Whatever the
// header claims, nothing is allocated beyond the input's own size, and a set that parses is
// consistent (its counts match its model).
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "solve/policy_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string error;
  const auto set = mdptrack::solve::ParsePolicyBytes(std::span<const uint8_t>(data, size),
                                                     "fuzz.policy", &error);
  if (set) {
    const size_t states = mdptrack::model::StatesPerSpeed(set->params);
    if (set->speeds.size() != static_cast<size_t>(set->params.target_speed_count)) {
      __builtin_trap();
    }
    for (const auto& s : set->speeds) {
      if (s.action.size() != states || s.value.size() != states) __builtin_trap();
    }
  } else if (error.empty()) {
    __builtin_trap();  // every refusal says why
  }
  return 0;
}
