#pragma once
// Small models for fast tests (also under ASan).

#include "mdptrack/model/model_params.hpp"
#include "solve/solver.hpp"

namespace mdptrack::solve::testing {

/// 11 x 11 vertices of 12 m, 16 headings, 5 actions, Table I otherwise: 1936 states.
inline model::ModelParams SmallParams() {
  model::ModelParams p = model::Table1Params();
  p.grid_vertices_x = 11;
  p.grid_vertices_y = 11;
  p.heading_count = 16;
  p.target_speed_count = 3;
  for (int32_t& v : p.target_speed_mm_s) v = 0;
  p.target_speed_mm_s[0] = 0;
  p.target_speed_mm_s[1] = 4000;
  p.target_speed_mm_s[2] = 11000;
  return p;
}

/// Table I physics on a 35 x 35 vertex grid (408 m): the regimes fit, 78 k states per speed.
inline model::ModelParams RegimeParams(int32_t speed_mm_s) {
  model::ModelParams p = model::Table1Params();
  p.grid_vertices_x = 35;
  p.grid_vertices_y = 35;
  p.target_speed_count = 1;
  for (int32_t& v : p.target_speed_mm_s) v = 0;
  p.target_speed_mm_s[0] = speed_mm_s;
  return p;
}

inline SolveOptions TestOptions() {
  SolveOptions o;
  o.threads = 2;
  return o;
}

}  // namespace mdptrack::solve::testing
