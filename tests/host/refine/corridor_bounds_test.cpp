// Host tests of the corridor engine's Init at the edges of its contract: a caller's shape
// outside its ranges, a caller's arena too small for its shape (each span in turn), each
// config bound, a model refused by model::Validate, a reach beyond the fine-distance root's
// range, the default speed clamp for max_speed_q16 0, and DefaultCorridorConfig for a model
// without (or with too many) target speeds.
#include <cstdint>
#include <span>
#include <vector>

#include "mdptrack/model/model_params.hpp"
#include "mdptrack/refine/corridor.hpp"

// CppUTest last: its leak-detection macros must not see the standard headers.
#include <CppUTest/TestHarness.h>

namespace {

using mdptrack::model::ModelParams;
using namespace mdptrack::refine;

// Storage for CorridorRefiner's arena sized for `s` (each span exactly as Init requires).
struct Arena {
  explicit Arena(const CorridorShape& s) {
    const auto width = static_cast<size_t>(2 * s.half_width_cells + 1);
    const size_t cells = width * width;
    const size_t padded = (width + 2) * (width + 2);
    const auto band = static_cast<size_t>(2 * s.half_band_headings + 1);
    const auto layers = static_cast<size_t>(s.horizon_steps + 1);
    value.resize(band * cells);
    blur.resize((band + 2) * padded);
    spread.resize((band + 2 * static_cast<size_t>(s.max_action_steps)) * cells);
    reward.resize(cells);
    tail.resize(cells);
    center_x.resize(layers);
    center_y.resize(layers);
    heading.resize(layers);
    action.resize(layers);
    stencil.resize(mdptrack::model::kMaxHeadings);
    stencil_valid.resize(mdptrack::model::kMaxHeadings);
  }
  CorridorArenaView View() {
    return {value,    blur,    spread, reward,  tail,         center_x,
            center_y, heading, action, stencil, stencil_valid};
  }
  std::vector<int32_t> value, blur, spread, reward, tail, center_x, center_y, heading, action;
  std::vector<HeadingStencil> stencil;
  std::vector<uint8_t> stencil_valid;
};

constexpr CorridorShape kShape{4, 3, 2, 2};

}  // namespace

TEST_GROUP(CorridorBounds) {
  ModelParams params = mdptrack::model::Table1Params();
  CorridorConfig config = DefaultCorridorConfig(params);
};

// The caller's arena of the right size is accepted; each shape field just outside its range
// is refused (kBadConfig), whatever the arena.
TEST(CorridorBounds, ShapeOutsideItsRangesIsRefused) {
  Arena arena(kShape);
  CorridorRefiner fits(kShape, arena.View());
  CHECK(fits.Init(params, config) == CorridorStatus::kOk);
  const CorridorShape bad[] = {{0, 3, 2, 2},  {65, 3, 2, 2}, {4, 0, 2, 2},
                               {4, 33, 2, 2}, {4, 3, 0, 2},  {4, 3, 33, 2}};
  for (const CorridorShape& s : bad) {
    CorridorRefiner refiner(s, arena.View());
    CHECK(refiner.Init(params, config) == CorridorStatus::kBadConfig);
  }
  // A shape narrower than the model's actions (a negative width too) is the model's refusal
  // (kBadModel).
  for (const int32_t max_action_steps : {1, -1}) {
    CorridorRefiner few_actions({4, 3, 2, max_action_steps}, arena.View());
    CHECK(few_actions.Init(params, config) == CorridorStatus::kBadModel);
  }
}

// Each span of the arena one element short is refused (kBadConfig).
TEST(CorridorBounds, EachArenaSpanTooSmallIsRefused) {
  Arena arena(kShape);
  using Span = std::span<int32_t> CorridorArenaView::*;
  const Span spans[] = {
      &CorridorArenaView::value,    &CorridorArenaView::blur,    &CorridorArenaView::spread,
      &CorridorArenaView::reward,   &CorridorArenaView::tail,    &CorridorArenaView::center_x,
      &CorridorArenaView::center_y, &CorridorArenaView::heading, &CorridorArenaView::action};
  for (const Span span : spans) {
    CorridorArenaView view = arena.View();
    view.*span = (view.*span).first((view.*span).size() - 1);
    CorridorRefiner refiner(kShape, view);
    CHECK(refiner.Init(params, config) == CorridorStatus::kBadConfig);
  }
  // The stencils need one entry per model heading.
  const auto headings = static_cast<size_t>(params.heading_count);
  CorridorArenaView view = arena.View();
  view.stencil = view.stencil.first(headings - 1);
  CorridorRefiner short_stencil(kShape, view);
  CHECK(short_stencil.Init(params, config) == CorridorStatus::kBadConfig);
  view = arena.View();
  view.stencil_valid = view.stencil_valid.first(headings - 1);
  CorridorRefiner short_valid(kShape, view);
  CHECK(short_valid.Init(params, config) == CorridorStatus::kBadConfig);
}

// Each config bound, one beyond it (kBadConfig); the bounds themselves are accepted.
TEST(CorridorBounds, EachConfigBoundIsChecked) {
  Arena arena(kShape);
  CorridorRefiner refiner(kShape, arena.View());
  struct Case {
    int32_t CorridorConfig::*field;
    int32_t value;
    CorridorStatus status;
  };
  const Case cases[] = {
      {&CorridorConfig::fine_cell_mm, params.cell_mm + 1, CorridorStatus::kBadConfig},
      {&CorridorConfig::fine_cell_mm, params.cell_mm, CorridorStatus::kOk},
      {&CorridorConfig::goal_reward_q16, -1, CorridorStatus::kBadConfig},
      {&CorridorConfig::goal_reward_q16, (10000 << 16) + 1, CorridorStatus::kBadConfig},
      {&CorridorConfig::goal_reward_q16, 0, CorridorStatus::kOk},
      {&CorridorConfig::max_speed_q16, -1, CorridorStatus::kBadConfig},
      {&CorridorConfig::max_speed_q16, (100 << 16) + 1, CorridorStatus::kBadConfig},
      {&CorridorConfig::max_speed_q16, 100 << 16, CorridorStatus::kOk},
      {&CorridorConfig::refine_max_speed_q16, -1, CorridorStatus::kBadConfig},
      {&CorridorConfig::refine_max_speed_q16, (100 << 16) + 1, CorridorStatus::kBadConfig},
      {&CorridorConfig::refine_max_speed_q16, 100 << 16, CorridorStatus::kOk},
  };
  for (const Case& c : cases) {
    CorridorConfig bad = config;
    bad.*c.field = c.value;
    CHECK(refiner.Init(params, bad) == c.status);
  }
  // max_speed_q16 0 takes the default clamp.
  CorridorConfig zero = config;
  zero.max_speed_q16 = 0;
  CHECK(refiner.Init(params, zero) == CorridorStatus::kOk);
  LONGS_EQUAL(config.max_speed_q16, refiner.config().max_speed_q16);
}

// A model model::Validate refuses, and one whose corridor could reach more than 2^11 fine
// cells from the target (beyond fixed::IsqrtRoundedQ17's range): kBadModel. The reach is
// 0.54 km of grid, 0.9 km of flight and the window, over 0.5 m cells; without a discount its
// value bound stays far below the Q16 limit, so the reach is what refuses it.
TEST(CorridorBounds, ModelRefusals) {
  static StaticCorridorRefiner<> refiner;
  ModelParams bad = params;
  bad.step_ms = 0;
  CHECK(refiner.Init(bad, config) == CorridorStatus::kBadModel);
  ModelParams far = params;
  far.discount_ppm = 0;
  CorridorConfig fine = DefaultCorridorConfig(far);
  fine.fine_cell_mm = 500;
  fine.goal_reward_q16 = 0;
  fine.max_speed_q16 = 100 << 16;
  CHECK(refiner.Init(far, fine) == CorridorStatus::kBadModel);
  fine.fine_cell_mm = 1000;  // Half the reach in cells: accepted.
  CHECK(refiner.Init(far, fine) == CorridorStatus::kOk);
}

// The default speed clamp is the faster of the UAV and the fastest table speed; without a
// valid speed list, the UAV's speed alone.
TEST(CorridorBounds, DefaultConfigWithoutTargetSpeeds) {
  ModelParams fast = params;
  fast.target_speed_mm_s[fast.target_speed_count - 1] = 20000;
  LONGS_EQUAL(20 << 16, DefaultCorridorConfig(fast).max_speed_q16);
  const int32_t uav_q16 = static_cast<int32_t>((int64_t{params.uav_speed_mm_s} << 16) / 1000);
  for (const int32_t count : {0, mdptrack::model::kMaxTargetSpeeds + 1}) {
    fast.target_speed_count = count;
    LONGS_EQUAL(uav_q16, DefaultCorridorConfig(fast).max_speed_q16);
  }
}
