#pragma once
/// Mirror-symmetric synthetic policies with the structure of a solved orbit policy (a few runs
/// per row, boundaries that drift slowly between rows, headings and speeds). For tests and
/// benchmarks of the table format without running the solver.

#include <cstdint>
#include <vector>

#include "mdptrack/model/model_params.hpp"
#include "pack/encoder.hpp"
#include "solve/policy_file.hpp"

namespace mdptrack::pack {

/// The actions of speed index `speed_index` of `params` (which must pass model::Validate).
/// `seed` perturbs the orbit radius and bias so that different seeds give different tables.
[[nodiscard]] SpeedActions SyntheticSpeedActions(const model::ModelParams& params,
                                                 int32_t speed_index, uint32_t seed);

/// The packed table of every speed of `params` with SyntheticSpeedActions(params, s, seed).
[[nodiscard]] std::vector<uint8_t> SyntheticTableBlob(const model::ModelParams& params,
                                                      uint32_t seed);

/// A policy set as `mdptrack solve` would write it, with SyntheticSpeedActions(params, s, seed)
/// for every speed and zero values (for tests of pack and of policy files).
[[nodiscard]] solve::PolicySet SyntheticPolicySet(const model::ModelParams& params, uint32_t seed);

/// A small valid model (for fast exhaustive tests): 15 x 11 grid, 16 headings, 5 actions,
/// 3 speeds.
[[nodiscard]] model::ModelParams SmallTestParams();

}  // namespace mdptrack::pack
