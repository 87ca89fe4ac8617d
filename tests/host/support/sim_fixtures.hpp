#pragma once
// What the simulator's tests share: the committed Table I set as every controller needs it,
// and the list of every registered controller. Both fail the running test instead of leaving
// anything out: a missing table or a controller that cannot be built is an error, not a
// smaller race.

#include <string>
#include <vector>

#include "sim/registry.hpp"

namespace mdptrack::test {

/// The committed Table I set: its policy (for the double controllers) and its packed table
/// (for the lib/ Tracker). Fails the test when the policy is missing or refused.
[[nodiscard]] sim::ControllerContext CommittedTableContext();

/// The name of every controller in sim::DefaultRegistry(), in registration order. Fails the
/// test, with the factory's reason, when one of them cannot be built in ctx.
[[nodiscard]] std::vector<std::string> EveryRegisteredController(const sim::ControllerContext& ctx);

}  // namespace mdptrack::test
