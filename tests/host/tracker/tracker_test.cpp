// Tracker: the fixed-point lookup pipeline against a double-precision pipeline, the defined
// safe behaviours, and the C ABI (mdptrack.h).
#include <Eigen/Dense>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "mdptrack/mdptrack.h"
#include "mdptrack/tracker/tracker.hpp"
#include "pack/encoder.hpp"
#include "solve/solver.hpp"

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
  mdptrack::model::ModelParams p = mdptrack::model::Table1Params();
  p.grid_vertices_x = 31;
  p.grid_vertices_y = 31;
  p.target_speed_count = 4;
  for (int32_t& v : p.target_speed_mm_s) v = 0;
  p.target_speed_mm_s[0] = 0;
  p.target_speed_mm_s[1] = 4000;
  p.target_speed_mm_s[2] = 8000;
  p.target_speed_mm_s[3] = 12000;
  return p;
}

struct Fixture {
  mdptrack::model::ModelParams params;
  mdptrack::solve::PolicySet policies;
  std::vector<uint8_t> blob;
  table::TableView view;
};

const Fixture& Shared() {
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

TEST_GROUP(TrackerLookupAgreement){};

// Issue 5 item 8: fixed-point frame + quantisation + table lookup agrees with the double
// pipeline on >= 99.9% of random states, and each disagreement sits at a rounding boundary.
TEST(TrackerLookupAgreement, FixedMatchesDoubleOnRandomStates) {
  const Fixture& f = Shared();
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

TEST_GROUP(TrackerBehaviour) {
  tracker::Tracker* t = nullptr;
  void setup() override { t = new tracker::Tracker(); }
  void teardown() override { delete t; }
  void InitLookup() {
    auto config = tracker::DefaultConfig(Shared().params);
    config.mode = tracker::ControllerMode::kLookup;
    CHECK(t->Init(Shared().view, config) == tracker::InitStatus::kOk);
  }
};

TEST(TrackerBehaviour, UninitialisedHoldsHeading) {
  const auto c = t->Update(nullptr, {0, 0, Angle()});
  LONGS_EQUAL(0, c.action_steps);
  CHECK(c.status & tracker::kStatusNotInitialised);
  CHECK(c.source == tracker::CommandSource::kHoldHeading);
}

TEST(TrackerBehaviour, InitRefusesEmptyTableAndBadConfig) {
  table::TableView empty;
  CHECK(t->Init(empty, tracker::DefaultConfig(Shared().params)) ==
        tracker::InitStatus::kEmptyTable);
  auto config = tracker::DefaultConfig(Shared().params);
  config.estimator_config.step_ms = 500;
  CHECK(t->Init(Shared().view, config) == tracker::InitStatus::kStepMismatch);
  config = tracker::DefaultConfig(Shared().params);
  config.estimator_config.obs_sigma_mm = -1;
  CHECK(t->Init(Shared().view, config) == tracker::InitStatus::kBadEstimatorConfig);
  CHECK_FALSE(t->initialised());
}

TEST(TrackerBehaviour, NoObservationYetHoldsHeading) {
  InitLookup();
  const auto c = t->Update(nullptr, {0, 0, Angle()});
  LONGS_EQUAL(0, c.action_steps);
  CHECK(c.status & tracker::kStatusNoTarget);
  CHECK(c.status & tracker::kStatusNoObservation);
}

TEST(TrackerBehaviour, LookupCommandIsTheTableActionAtTheGridState) {
  InitLookup();
  // A target driving along +x at 4 m/s, the UAV 100 m to its left, both observed each step.
  for (int step = 0; step < 20; ++step) {
    const mdptrack::estimate::Observation obs{4000 * step, 0};
    const auto c = t->Update(&obs, {4000 * step - 50000, 100000, Angle()});
    const auto& info = t->last_step();
    if (!info.grid_state.in_grid) continue;
    LONGS_EQUAL(table::Action(Shared().view, info.grid_state.speed_index, info.grid_state.ix,
                              info.grid_state.iy, info.grid_state.heading),
                c.action_steps);
    CHECK(c.source == tracker::CommandSource::kLookup);
  }
}

TEST(TrackerBehaviour, OutsideGridTurnsTowardTarget) {
  InitLookup();
  // Target at the origin, UAV 5 km east heading north: the target is to the left (CCW).
  const mdptrack::estimate::Observation obs{0, 0};
  const tracker::OwnState own{5000000, 0, Angle::QuarterTurn()};
  auto c = t->Update(&obs, own);
  CHECK(c.status & tracker::kStatusOutsideGrid);
  CHECK(c.source == tracker::CommandSource::kTurnToTarget);
  LONGS_EQUAL(2, c.action_steps);
  // Heading south instead: the target is to the right.
  c = t->Update(&obs, {5000000, 0, -Angle::QuarterTurn()});
  LONGS_EQUAL(-2, c.action_steps);
  // Heading straight at it (west): no turn.
  c = t->Update(&obs, {5000000, 0, Angle::HalfTurn()});
  LONGS_EQUAL(0, c.action_steps);
}

TEST(TrackerBehaviour, SpeedBeyondTableIsClampedAndFlagged) {
  InitLookup();
  // 20 m/s target, beyond the 12 m/s table end.
  tracker::Command c{};
  for (int step = 0; step < 6; ++step) {
    const mdptrack::estimate::Observation obs{20000 * step, 0};
    c = t->Update(&obs, {20000 * step - 30000, 30000, Angle()});
  }
  CHECK(c.status & tracker::kStatusSpeedClamped);
  LONGS_EQUAL(Shared().params.target_speed_count - 1, t->last_step().grid_state.speed_index);
}

TEST(TrackerBehaviour, OutOfRangeObservationIsIgnoredAndEstimateKept) {
  InitLookup();
  const mdptrack::estimate::Observation good{1000, 2000};
  (void)t->Update(&good, {0, 0, Angle()});
  const auto before = t->estimate();
  const mdptrack::estimate::Observation bad{std::numeric_limits<int32_t>::max(), 0};
  const auto c = t->Update(&bad, {0, 0, Angle()});
  CHECK(c.status & tracker::kStatusObservationInvalid);
  LONGS_EQUAL(before.x_mm, t->estimate().x_mm);
  LONGS_EQUAL(before.y_mm, t->estimate().y_mm);
}

TEST(TrackerBehaviour, CommandUnitsMatchTheAction) {
  InitLookup();
  const mdptrack::estimate::Observation obs{0, 0};
  const auto c = t->Update(&obs, {5000000, 0, Angle::QuarterTurn()});
  LONGS_EQUAL(2, c.action_steps);
  const double heading_change = 2.0 * 2.0 * kPi / 64.0;
  const double omega = heading_change / 1.0;
  const double bank = std::atan(12.0 * omega / 9.80665);
  // Q16 rounding of each quantity (1.5e-5) plus the Q16 product in the bank angle's
  // argument: 1e-4 rad covers both.
  DOUBLES_EQUAL(heading_change, c.heading_change_rad.raw() / 65536.0, 1e-4);
  DOUBLES_EQUAL(omega, c.turn_rate_rad_s.raw() / 65536.0, 1e-4);
  DOUBLES_EQUAL(bank, c.bank_angle_rad.raw() / 65536.0, 1e-4);
}

TEST(TrackerBehaviour, OnlineModeRefinesInsideTheGrid) {
  auto config = tracker::DefaultConfig(Shared().params);
  CHECK(t->Init(Shared().view, config) == tracker::InitStatus::kOk);
  tracker::Command c{};
  for (int step = 0; step < 10; ++step) {
    const mdptrack::estimate::Observation obs{4000 * step, 0};
    c = t->Update(&obs, {4000 * step - 50000, 60000, Angle()});
  }
  CHECK(c.source == tracker::CommandSource::kRefine);
  CHECK(c.action_steps >= -2 && c.action_steps <= 2);
}

TEST_GROUP(CApi){};

TEST(CApi, InitValidatesTheBlob) {
  static mdptrack_tracker storage;
  const auto& blob = Shared().blob;
  LONGS_EQUAL(MDPTRACK_ERR_NULL,
              mdptrack_tracker_init(nullptr, blob.data(), blob.size(), MDPTRACK_CONTROLLER_LOOKUP));
  LONGS_EQUAL(MDPTRACK_ERR_BAD_CONTROLLER,
              mdptrack_tracker_init(&storage, blob.data(), blob.size(), 7));
  std::vector<uint8_t> corrupt = blob;
  corrupt[corrupt.size() / 2] ^= 0x5a;
  LONGS_EQUAL(
      MDPTRACK_ERR_TABLE + static_cast<int>(table::TableStatus::kBadPayloadCrc),
      mdptrack_tracker_init(&storage, corrupt.data(), corrupt.size(), MDPTRACK_CONTROLLER_LOOKUP));
  LONGS_EQUAL(MDPTRACK_ERR_TABLE + static_cast<int>(table::TableStatus::kTooSmall),
              mdptrack_tracker_init(&storage, blob.data(), 3, MDPTRACK_CONTROLLER_LOOKUP));
  // A failed init leaves no live tracker behind.
  mdptrack_own_state own{0, 0, 0};
  mdptrack_command cmd{};
  LONGS_EQUAL(MDPTRACK_ERR_NOT_INITIALISED, mdptrack_tracker_update(&storage, nullptr, &own, &cmd));
  CHECK(cmd.status_flags & MDPTRACK_FLAG_NOT_INITIALISED);
}

TEST(CApi, UpdateMatchesTheCppObject) {
  static mdptrack_tracker storage;
  const auto& blob = Shared().blob;
  LONGS_EQUAL(MDPTRACK_OK, mdptrack_tracker_init(&storage, blob.data(), blob.size(),
                                                 MDPTRACK_CONTROLLER_LOOKUP));
  tracker::Tracker reference;
  auto config = tracker::DefaultConfig(Shared().params);
  config.mode = tracker::ControllerMode::kLookup;
  CHECK(reference.Init(Shared().view, config) == tracker::InitStatus::kOk);
  for (int step = 0; step < 30; ++step) {
    const mdptrack_observation obs{3000 * step, 1000 * step};
    const mdptrack_own_state own{3000 * step - 80000, 40000, 65536 / 4};
    mdptrack_command cmd{};
    LONGS_EQUAL(MDPTRACK_OK,
                mdptrack_tracker_update(&storage, step % 4 == 3 ? nullptr : &obs, &own, &cmd));
    const mdptrack::estimate::Observation cobs{obs.x_mm, obs.y_mm};
    const auto expect =
        reference.Update(step % 4 == 3 ? nullptr : &cobs,
                         {own.x_mm, own.y_mm, Angle::FromRadQ16(Q16::FromRaw(own.heading_q16))});
    LONGS_EQUAL(expect.action_steps, cmd.action_steps);
    LONGS_EQUAL(expect.status, cmd.status_flags);
    LONGS_EQUAL(expect.bank_angle_rad.raw(), cmd.bank_angle_q16);
  }
}

TEST(CApi, FloatBoundaryRejectsNanAndInf) {
  static mdptrack_tracker storage;
  const auto& blob = Shared().blob;
  LONGS_EQUAL(MDPTRACK_OK, mdptrack_tracker_init(&storage, blob.data(), blob.size(),
                                                 MDPTRACK_CONTROLLER_LOOKUP));
  mdptrack_command cmd{};
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  LONGS_EQUAL(MDPTRACK_ERR_BAD_INPUT,
              mdptrack_tracker_update_f(&storage, 1, 0.0f, 0.0f, nan, 0.0f, 0.0f, &cmd));
  LONGS_EQUAL(0, cmd.action_steps);
  LONGS_EQUAL(MDPTRACK_ERR_BAD_INPUT,
              mdptrack_tracker_update_f(&storage, 1, 0.0f, 0.0f, 0.0f, 0.0f, inf, &cmd));
  LONGS_EQUAL(MDPTRACK_OK,
              mdptrack_tracker_update_f(&storage, 1, 10.0f, 20.0f, -50.0f, 0.0f, 0.5f, &cmd));
  LONGS_EQUAL(MDPTRACK_OK,
              mdptrack_tracker_update_f(&storage, 1, nan, 20.0f, -50.0f, 0.0f, 0.5f, &cmd));
  CHECK(cmd.status_flags & MDPTRACK_FLAG_OBSERVATION_INVALID);
  LONGS_EQUAL(MDPTRACK_ERR_NULL,
              mdptrack_tracker_update_f(&storage, 0, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, nullptr));
}
