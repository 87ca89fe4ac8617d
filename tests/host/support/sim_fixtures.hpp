#pragma once
// What the simulator's tests share: the committed Table I set as every controller needs it,
// the list of every registered controller, and a race of all of them. Both fail the running test
// instead of leaving anything out: a missing table or a controller that cannot be built is an
// error, not a smaller race.

#include <string>
#include <vector>

#include "sim/batch.hpp"
#include "sim/registry.hpp"

namespace mdptrack::test {

/// The committed Table I set: its policy (for the double controllers) and its packed table
/// (for the lib/ Tracker). Fails the test when the policy is missing or refused.
[[nodiscard]] sim::ControllerContext CommittedTableContext();

/// The name of every controller in sim::DefaultRegistry(), in registration order. Fails the
/// test, with the factory's reason, when one of them cannot be built in ctx.
[[nodiscard]] std::vector<std::string> EveryRegisteredController(const sim::ControllerContext& ctx);

/// A race of every registered controller on the committed Table I set: the given scenarios,
/// truncated to max_steps (0: whole), seeds runs each, with a reduced oracle search; two worker
/// threads, no tracks kept.
[[nodiscard]] sim::BatchOptions EveryControllerRace(std::vector<std::string> scenarios,
                                                    int32_t max_steps, int32_t seeds,
                                                    const sim::OracleOptions& oracle);

}  // namespace mdptrack::test
