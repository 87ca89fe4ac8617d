#pragma once
// Reduced Table I models for fast tests (also under the sanitizers): the one home of every
// test's small model. Header-only and heap-free.

#include <cstddef>
#include <cstdint>
#include <initializer_list>

#include "mdptrack/model/model_params.hpp"

namespace mdptrack::test {

/// Table I (airframe, cell, headings, actions, discount) on a vertices_x x vertices_y grid
/// with the given target speeds (mm/s, ascending, at most model::kMaxTargetSpeeds); the unused
/// speed slots are 0.
inline model::ModelParams Table1With(int32_t vertices_x, int32_t vertices_y,
                                     std::initializer_list<int32_t> speeds_mm_s) {
  model::ModelParams p = model::Table1Params();
  p.grid_vertices_x = vertices_x;
  p.grid_vertices_y = vertices_y;
  p.target_speed_count = static_cast<int32_t>(speeds_mm_s.size());
  for (int32_t& v : p.target_speed_mm_s) v = 0;
  size_t i = 0;
  for (const int32_t v : speeds_mm_s) p.target_speed_mm_s[i++] = v;
  return p;
}

}  // namespace mdptrack::test
