// The coarse policy the portable refine tests (refine_test.cpp) run on, provided per build:
//   host (refine_host_test.cpp): Table I physics on a 31 x 31 grid, speeds 0, 3, 6, 9, 12 m/s,
//     solved by host_tools at first use;
//   firmware (tests/firmware/unit/src/refine_table1.cpp): the committed Table I in flash.
// Plus the input and configuration helpers both test files use.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

#include "mdptrack/model/model_params.hpp"
#include "mdptrack/refine/corridor.hpp"

namespace mdptrack::test {

/// A coarse model and its policy lookup.
struct RefineTestCoarse {
  model::ModelParams params;
  refine::CoarseLookup lookup;
};

/// The coarse policy for this build (made once).
const RefineTestCoarse& TestCoarse();

/// The defaults without the speed gate: the tests exercise the refinement at every speed.
inline refine::CorridorConfig UngatedConfig(const model::ModelParams& p) {
  refine::CorridorConfig c = refine::DefaultCorridorConfig(p);
  c.refine_max_speed_q16 = 0;
  return c;
}

/// A uniformly random state inside the coarse grid, speed in [0, speed_max_m_s].
inline refine::CorridorInput RandomInput(std::mt19937& rng, const model::ModelParams& p,
                                         double speed_max_m_s) {
  const double half_m = (p.grid_vertices_x - 1) / 2 * p.cell_mm / 1000.0;
  std::uniform_real_distribution<double> pos(-half_m, half_m);
  std::uniform_real_distribution<double> speed(0.0, speed_max_m_s);
  std::uniform_int_distribution<int32_t> heading(0, p.heading_count - 1);
  refine::CorridorInput in;
  in.x_q16 = static_cast<int32_t>(std::lround(pos(rng) * 65536.0));
  in.y_q16 = static_cast<int32_t>(std::lround(pos(rng) * 65536.0));
  in.heading_index = heading(rng);
  in.speed_q16 = static_cast<int32_t>(std::lround(speed(rng) * 65536.0));
  return in;
}

}  // namespace mdptrack::test
