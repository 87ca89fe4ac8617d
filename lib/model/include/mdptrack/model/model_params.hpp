#pragma once
/// The model of the paper (Sec. II-III, Table I) as plain integers.
///
/// One definition for every consumer: the double-precision solver (host_tools/solve), the
/// table header (lib/table), the frame transform and the fixed-point refinement. Integers in
/// SI sub-units make the model exact, hashable and free of floating point on the MCU.
///
/// Conventions used everywhere in mdptrack:
/// - The target frame has the target at the origin moving along +x.
/// - Grid vertex ix in [0, grid_vertices_x) sits at x = (ix - (grid_vertices_x - 1) / 2) * cell;
///   likewise for y. Both counts are odd, so the target sits on a vertex and the grid is
///   mirror-symmetric about y = 0.
/// - Heading index k in [0, heading_count) means theta = k * 2*pi / heading_count, counter-
///   clockwise from +x (the target's velocity).
/// - Action a in [-(action_count-1)/2, +(action_count-1)/2] changes the heading index by a;
///   positive is counter-clockwise (a left turn).
/// - Flat state index: ((k * grid_vertices_y) + iy) * grid_vertices_x + ix.

#include <cstddef>
#include <cstdint>

namespace mdptrack::model {

inline constexpr int32_t kMaxTargetSpeeds = 32;
inline constexpr int32_t kMaxHeadings = 256;
inline constexpr int32_t kMaxActions = 9;
inline constexpr int32_t kMaxGridVertices = 1023;

struct ModelParams {
  int32_t uav_speed_mm_s;       ///< UAV airspeed u (Table I: 12 m/s).
  int32_t min_turn_radius_mm;   ///< R = u^2 / (g tan(phi_max)) (Table I: 60 m).
  int32_t step_ms;              ///< Decision step Delta_T (Table I: 1 s).
  int32_t heading_count;        ///< m, discretised headings (Table I: 64).
  int32_t action_count;         ///< Odd number of heading-change actions (Table I: 5).
  int32_t grid_vertices_x;      ///< Odd vertex count along x (Table I: 59 = 700 m / 12 m).
  int32_t grid_vertices_y;      ///< Odd vertex count along y.
  int32_t cell_mm;              ///< Grid cell width and height g_w = g_h (Table I: 12 m).
  int32_t c_max_mm;             ///< Max sensor range C_max in r(s) = C_max - |q| (300 m).
  int32_t discount_ppm;         ///< gamma in parts per million (Table I: 0.95).
  int32_t heading_keep_ppm;     ///< p, probability the intended heading is kept (ppm).
  int32_t distance_epsilon_um;  ///< epsilon added to vertex distances, eq. (1) (1e-4 m).
  int32_t target_speed_count;   ///< Number of target speeds solved (Table I: 13).
  int32_t target_speed_mm_s[kMaxTargetSpeeds];  ///< Ascending; unused entries are 0.
};

/// The number of int32_t fields of a ModelParams: 13 scalars, then target_speed_mm_s.
inline constexpr uint32_t kParamFieldCount = 13U + static_cast<uint32_t>(kMaxTargetSpeeds);

/// Points fields[i] at the i-th int32_t field of `p` in declaration order: the one field order
/// of ModelHash and of the stored formats (lib/table's header, host_tools' policy files).
/// `Params` is ModelParams or const ModelParams, `Int` int32_t or const int32_t.
template <typename Params, typename Int>
void ParamFields(Params& p, Int* fields[kParamFieldCount]) {
  Int* scalars[13] = {
      &p.uav_speed_mm_s,    &p.min_turn_radius_mm, &p.step_ms,          &p.heading_count,
      &p.action_count,      &p.grid_vertices_x,    &p.grid_vertices_y,  &p.cell_mm,
      &p.c_max_mm,          &p.discount_ppm,       &p.heading_keep_ppm, &p.distance_epsilon_um,
      &p.target_speed_count};
  for (uint32_t i = 0; i < 13U; ++i) fields[i] = scalars[i];
  for (uint32_t i = 0; i < static_cast<uint32_t>(kMaxTargetSpeeds); ++i) {
    fields[13U + i] = &p.target_speed_mm_s[i];
  }
}

/// Why a ModelParams was refused.
enum class ModelStatus : uint8_t {
  kOk = 0,
  kBadUavSpeed,
  kBadTurnRadius,
  kBadStep,
  kBadHeadingCount,
  kBadActionCount,
  kBadGrid,
  kBadCell,
  kBadRange,
  kBadDiscount,
  kBadHeadingKeep,
  kBadEpsilon,
  kBadTargetSpeeds,
};

/// Checks every field against the limits above (counts, oddness, ascending speeds, ranges
/// that keep every product used by the solver and the fixed-point code inside int32).
[[nodiscard]] ModelStatus Validate(const ModelParams& params);

/// 64-bit FNV-1a over the fields in declaration order, each as 4 little-endian bytes, with
/// the unused target-speed slots included as zeros. Identifies a model in files and tables.
[[nodiscard]] uint64_t ModelHash(const ModelParams& params);

/// Number of states of one target speed: headings * vertices_x * vertices_y.
[[nodiscard]] constexpr size_t StatesPerSpeed(const ModelParams& p) {
  return static_cast<size_t>(p.heading_count) * static_cast<size_t>(p.grid_vertices_x) *
         static_cast<size_t>(p.grid_vertices_y);
}

/// Flat state index; see the conventions above. No bounds check: callers validate.
[[nodiscard]] constexpr size_t StateIndex(const ModelParams& p, int32_t ix, int32_t iy,
                                          int32_t heading) {
  return (static_cast<size_t>(heading) * static_cast<size_t>(p.grid_vertices_y) +
          static_cast<size_t>(iy)) *
             static_cast<size_t>(p.grid_vertices_x) +
         static_cast<size_t>(ix);
}

/// Largest heading-change magnitude, (action_count - 1) / 2.
[[nodiscard]] constexpr int32_t MaxActionSteps(const ModelParams& p) {
  return (p.action_count - 1) / 2;
}

/// The paper's Table I model with heading_keep p = 0.8 (the paper leaves p open).
[[nodiscard]] ModelParams Table1Params();

/// The default set's model: Table I's, with the target speeds 0..12 m/s every 1 m/s, then 14,
/// 17 and 20 m/s. Seen from the air mass a wind adds to the target's speed, so the set serves
/// relative speeds up to the airspeed + 8 m/s (a 13 m/s target into a 7 m/s headwind); still
/// air decides as on Table I except where a noisy estimate exceeds 12.5 m/s.
[[nodiscard]] ModelParams TableWindParams();

}  // namespace mdptrack::model
