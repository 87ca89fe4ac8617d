// Host-only tests of lib/tracker: the fixed-point lookup pipeline against a double-precision
// pipeline (Eigen rotation, the solver's own policies), and the solved reduced model that
// Shared() provides to the portable tests (tracker_test.cpp) on the host.
#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "mdptrack/mdptrack.h"
#include "mdptrack/tracker/tracker.hpp"
#include "pack/encoder.hpp"
#include "pack/synthetic_policy.hpp"
#include "solve/solver.hpp"
#include "support/small_models.hpp"
#include "tracker_test_table.hpp"

// CppUTest last: its leak-detector macros redefine new.
#include <CppUTest/TestHarness.h>

namespace {

using mdptrack::fixed::Angle;
using mdptrack::fixed::Q16;
namespace tracker = mdptrack::tracker;
namespace table = mdptrack::table;

// A reduced Table I model (same airframe, cell, headings, actions, discount; a 31 x 31 grid
// and four speeds) so the solve in the fixture stays fast under the sanitizers.
mdptrack::model::ModelParams TestParams() {
  return mdptrack::test::Table1With(31, 31, {0, 4000, 8000, 12000});
}

struct Fixture {
  mdptrack::model::ModelParams params;
  mdptrack::solve::PolicySet policies;
  std::vector<uint8_t> blob;
  table::TableView view;
};

const Fixture& Solved() {
  static const Fixture fixture = [] {
    Fixture f;
    f.params = TestParams();
    std::string error;
    mdptrack::solve::SolveOptions options;
    options.threads = 2;
    auto solved = mdptrack::solve::SolveAll(f.params, options, &error);
    if (!solved) FAIL(error.c_str());
    f.policies = std::move(*solved);
    std::vector<mdptrack::pack::SpeedActions> actions;
    for (const auto& s : f.policies.speeds) actions.push_back(s.action);
    auto packed = mdptrack::pack::EncodeTable(f.params, actions);
    if (packed.status != mdptrack::pack::PackStatus::kOk) FAIL(packed.message.c_str());
    f.blob = std::move(packed.blob);
    if (table::Load(f.blob, &f.view) != table::TableStatus::kOk) FAIL("table did not load");
    return f;
  }();
  return fixture;
}

constexpr double kPi = 3.14159265358979323846;

Angle AngleFromRad(double rad) {
  return Angle::FromRadQ16(Q16::FromRaw(static_cast<int32_t>(std::lround(rad * 65536.0))));
}
double RadFromAngle(Angle a) { return a.raw_bam32() * (kPi / 2147483648.0); }

// The double pipeline: Eigen rotation into the target frame, nearest vertex, nearest heading
// and nearest speed, then the solver's own policy array.
struct DoubleState {
  double x_m, y_m, theta_rad, speed_m_s;
};
struct DoubleGrid {
  int ix, iy, k, s;
  bool in_grid;
};

DoubleState DoubleFrame(double ux, double uy, double uh, double tx, double ty, double course,
                        double speed) {
  const Eigen::Vector2d rel = Eigen::Rotation2Dd(-course) * Eigen::Vector2d(ux - tx, uy - ty);
  double theta = std::remainder(uh - course, 2.0 * kPi);
  return {rel.x(), rel.y(), theta, speed};
}

DoubleGrid DoubleQuantise(const DoubleState& s, const mdptrack::model::ModelParams& p) {
  const double cell_m = p.cell_mm / 1000.0;
  const int half_x = (p.grid_vertices_x - 1) / 2;
  const int half_y = (p.grid_vertices_y - 1) / 2;
  DoubleGrid g{};
  g.ix = static_cast<int>(std::lround(s.x_m / cell_m)) + half_x;
  g.iy = static_cast<int>(std::lround(s.y_m / cell_m)) + half_y;
  g.in_grid = g.ix >= 0 && g.ix < p.grid_vertices_x && g.iy >= 0 && g.iy < p.grid_vertices_y;
  const double step = 2.0 * kPi / p.heading_count;
  g.k = static_cast<int>(std::lround(s.theta_rad / step)) % p.heading_count;
  if (g.k < 0) g.k += p.heading_count;
  int best = 0;
  for (int i = 1; i < p.target_speed_count; ++i) {
    if (std::abs(p.target_speed_mm_s[i] / 1000.0 - s.speed_m_s) <
        std::abs(p.target_speed_mm_s[best] / 1000.0 - s.speed_m_s)) {
      best = i;
    }
  }
  g.s = best;
  return g;
}

// Distance of a value to the nearest rounding boundary (half-integers) in units of `unit`.
double BoundaryDistance(double value, double unit) {
  const double f = value / unit - std::floor(value / unit);
  return std::abs(f - 0.5) * unit;
}

}  // namespace

const mdptrack::test::TrackerTestTable& mdptrack::test::Shared() {
  static const TrackerTestTable table{Solved().params, Solved().view, Solved().blob};
  return table;
}

TEST_GROUP(TrackerLookupAgreement){};

// The fixed-point frame + quantisation + table lookup agrees with the double
// pipeline on >= 99.9% of random states, and each disagreement sits at a rounding boundary.
TEST(TrackerLookupAgreement, FixedMatchesDoubleOnRandomStates) {
  const Fixture& f = Solved();
  const auto& p = f.params;
  std::mt19937_64 rng(20261213);
  const double half_extent_m = (p.grid_vertices_x - 1) / 2 * p.cell_mm / 1000.0;
  std::uniform_real_distribution<double> rel(-half_extent_m, half_extent_m);
  std::uniform_real_distribution<double> world(-50000.0, 50000.0);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> speed(0.0, 14.0);
  constexpr int kSamples = 100000;
  int agree = 0;
  int boundary = 0;
  for (int i = 0; i < kSamples; ++i) {
    // Target in the world; UAV placed relative to it so most states land in the grid.
    const int32_t tx_mm = static_cast<int32_t>(std::lround(world(rng) * 1000.0));
    const int32_t ty_mm = static_cast<int32_t>(std::lround(world(rng) * 1000.0));
    const int32_t ux_mm = tx_mm + static_cast<int32_t>(std::lround(rel(rng) * 1000.0));
    const int32_t uy_mm = ty_mm + static_cast<int32_t>(std::lround(rel(rng) * 1000.0));
    const Angle heading = AngleFromRad(angle(rng));
    const Angle course = AngleFromRad(angle(rng));
    const Q16 speed_m_s = Q16::FromRaw(static_cast<int32_t>(std::lround(speed(rng) * 65536.0)));

    const auto fs =
        mdptrack::frame::ToTargetFrame({ux_mm, uy_mm, heading}, {tx_mm, ty_mm, course, speed_m_s});
    const auto fg = mdptrack::frame::ToGridState(fs, p);
    const DoubleState ds =
        DoubleFrame(ux_mm / 1000.0, uy_mm / 1000.0, RadFromAngle(heading), tx_mm / 1000.0,
                    ty_mm / 1000.0, RadFromAngle(course), speed_m_s.raw() / 65536.0);
    const DoubleGrid dg = DoubleQuantise(ds, p);
    const int fixed_action =
        fg.in_grid ? table::Action(f.view, fg.speed_index, fg.ix, fg.iy, fg.heading) : 99;
    const int double_action = dg.in_grid
                                  ? f.policies.speeds[static_cast<size_t>(dg.s)]
                                        .action[mdptrack::model::StateIndex(p, dg.ix, dg.iy, dg.k)]
                                  : 99;
    if (fixed_action == double_action && fg.in_grid == dg.in_grid) {
      ++agree;
      continue;
    }
    // A disagreement must come from a different rounding of x, y, theta or speed, with the
    // double state within the frame's error bound of that boundary: the frame is exact to
    // 0.5 mm + 2.8e-9 * |offset| (lib/frame), so 2 mm covers it with margin; heading and
    // is exact up to its BAM32 input rounding (1e-4 rad covers it); the speed is rounded to
    // whole mm/s before the nearest table speed is picked, so 1e-3 m/s.
    const double cell_m = p.cell_mm / 1000.0;
    const bool near_x = BoundaryDistance(ds.x_m, cell_m) < 0.002;
    const bool near_y = BoundaryDistance(ds.y_m, cell_m) < 0.002;
    const bool near_k = BoundaryDistance(ds.theta_rad, 2.0 * kPi / p.heading_count) < 1e-4;
    bool near_s = false;
    for (int s = 1; s < p.target_speed_count; ++s) {
      const double mid = (p.target_speed_mm_s[s] + p.target_speed_mm_s[s - 1]) / 2000.0;
      near_s = near_s || std::abs(ds.speed_m_s - mid) < 1e-3;
    }
    if (!(near_x || near_y || near_k || near_s)) {
      std::printf(
          "\nfixed ix=%d iy=%d k=%d s=%d in=%d a=%d | double ix=%d iy=%d k=%d s=%d in=%d a=%d"
          " | x=%.6f y=%.6f th=%.6f v=%.6f\n",
          fg.ix, fg.iy, fg.heading, fg.speed_index, fg.in_grid, fixed_action, dg.ix, dg.iy, dg.k,
          dg.s, dg.in_grid, double_action, ds.x_m, ds.y_m, ds.theta_rad, ds.speed_m_s);
    }
    CHECK_TEXT(near_x || near_y || near_k || near_s, "disagreement away from any boundary");
    ++boundary;
  }
  const double agreement_pct = 100.0 * agree / kSamples;
  std::printf(
      "\nlookup_action_agreement_pct: %.4f\nlookup_boundary_disagreements: %d\n"
      "lookup_agreement_samples: %d\n",
      agreement_pct, boundary, kSamples);
  CHECK(agreement_pct >= 99.9);
}

TEST_GROUP(CApiEngineRefusal){};

// A table that loads but that the corridor cannot serve (48 headings: 256 is no multiple of
// 48) is refused by the C init with MDPTRACK_ERR_TRACKER_CONFIG, and the tracker is left
// uninitialised; the lookup controller serves the same table.
TEST(CApiEngineRefusal, ATableTheCorridorCannotServeIsATrackerConfigError) {
  mdptrack::model::ModelParams p = mdptrack::pack::SmallTestParams();
  p.heading_count = 48;
  const std::vector<uint8_t> blob = mdptrack::pack::SyntheticTableBlob(p, 5);
  CHECK(!blob.empty());
  static mdptrack_tracker storage;
  static mdptrack_corridor_arena arena;
  LONGS_EQUAL(MDPTRACK_ERR_TRACKER_CONFIG,
              mdptrack_tracker_init_corridor(&storage, &arena, blob.data(), blob.size()));
  const mdptrack_own_state own{};
  mdptrack_command command{};
  LONGS_EQUAL(MDPTRACK_ERR_NOT_INITIALISED,
              mdptrack_tracker_update(&storage, 0, nullptr, &own, nullptr, &command));
  CHECK((command.status_flags & MDPTRACK_FLAG_NOT_INITIALISED) != 0U);
  LONGS_EQUAL(MDPTRACK_OK, mdptrack_tracker_init(&storage, blob.data(), blob.size(),
                                                 MDPTRACK_CONTROLLER_LOOKUP));
}
