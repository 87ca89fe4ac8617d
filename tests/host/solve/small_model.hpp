#pragma once
// Small models for fast tests (also under ASan).

#include "mdptrack/model/model_params.hpp"
#include "solve/solver.hpp"
#include "support/small_models.hpp"

namespace mdptrack::solve::testing {

/// 11 x 11 vertices of 12 m, 16 headings, 5 actions, Table I otherwise: 1936 states.
inline model::ModelParams SmallParams() {
  model::ModelParams p = test::Table1With(11, 11, {0, 4000, 11000});
  p.heading_count = 16;
  return p;
}

/// Table I physics on a 35 x 35 vertex grid (408 m): the regimes fit, 78 k states per speed.
inline model::ModelParams RegimeParams(int32_t speed_mm_s) {
  return test::Table1With(35, 35, {speed_mm_s});
}

inline SolveOptions TestOptions() {
  SolveOptions o;
  o.threads = 2;
  return o;
}

}  // namespace mdptrack::solve::testing
