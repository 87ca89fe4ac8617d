// A quick target-frame closed loop for choosing refine's defaults (not the project's
// simulator: no estimator, no world frame, the target at constant speed). The UAV follows the
// paper's model (expected position of the intended heading, heading noise p / (1-p)/2) from
// fixed starts; the policy is the committed Table I lookup, or lib/refine on top of it with a
// given goal reward. Prints the mean range to the target after a transient, per target speed.
//
//   refine_eval [default|long|wide|short] [goal_reward_m ...]   (default goal: 10 * C_max)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "mdptrack/model/model_params.hpp"
#include "mdptrack/refine/corridor.hpp"
#include "mdptrack/table/policy_table.hpp"
#include "table1.hpp"

namespace refine = mdptrack::refine;
namespace table = mdptrack::table;

namespace {

// Mean range (m) over steps [transient, steps) and starts; goal < 0 means lookup only.
template <typename CorridorRefiner>
double MeanRange(const mdptrack::model::ModelParams& p, const table::TableView& view,
                 CorridorRefiner& refiner, double goal_m, double speed_m_s) {
  const refine::CoarseLookup lookup{&table::ActionOf, &view};
  constexpr int kStarts = 8;
  constexpr int kSteps = 160;
  constexpr int kTransient = 40;
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const double u = p.uav_speed_mm_s / 1000.0;
  const double keep = p.heading_keep_ppm / 1e6;
  const int32_t m = p.heading_count;
  double sum = 0.0;
  int n = 0;
  for (int s = 0; s < kStarts; ++s) {
    double x = -150.0 + 40.0 * s;
    double y = 120.0 - 30.0 * s;
    int32_t k = (s * 9) % m;
    for (int t = 0; t < kSteps; ++t) {
      const refine::CorridorInput in{static_cast<int32_t>(std::lround(x * 65536.0)),
                                     static_cast<int32_t>(std::lround(y * 65536.0)), k,
                                     static_cast<int32_t>(std::lround(speed_m_s * 65536.0))};
      const refine::CorridorResult r = refiner.Decide(in, lookup);
      const int32_t a = goal_m < 0.0 ? r.lookup_action : r.action;
      const double phi = 2.0 * std::numbers::pi * (k + a) / m;
      x += u * std::cos(phi) - speed_m_s;
      y += u * std::sin(phi);
      const double draw = uni(rng);
      const int32_t noise = draw < keep ? 0 : (draw < keep + (1.0 - keep) / 2.0 ? -1 : 1);
      k = ((k + a + noise) % m + m) % m;
      if (t >= kTransient) {
        sum += std::hypot(x, y);
        ++n;
      }
    }
  }
  return sum / n;
}

template <typename CorridorRefiner>
int Run(const mdptrack::model::ModelParams& p, const table::TableView& view,
        const std::vector<double>& goals) {
  static CorridorRefiner refiner;
  std::printf("shape H %d w %d b %d\nspeed_m_s", CorridorRefiner::kShape.horizon_steps,
              CorridorRefiner::kShape.half_width_cells, CorridorRefiner::kShape.half_band_headings);
  for (const double g : goals) {
    if (g < 0.0) {
      std::printf("  lookup");
    } else {
      std::printf("  goal_%gm", g);
    }
  }
  std::printf("\n");
  for (const double v : {0.0, 1.5, 3.0, 4.5, 6.5, 8.5, 10.5, 11.5}) {
    std::printf("%9.1f", v);
    for (const double g : goals) {
      refine::CorridorConfig config = refine::DefaultCorridorConfig(p);
      config.refine_max_speed_q16 = 0;  // Refine at every speed: this loop compares speeds.
      config.goal_reward_q16 = g < 0.0 ? 0 : static_cast<int32_t>(std::lround(g * 65536.0));
      if (refiner.Init(p, config) != refine::CorridorStatus::kOk) return 1;
      std::printf("  %7.2f", MeanRange(p, view, refiner, g, v));
    }
    std::printf("\n");
  }
  return 0;
}

}  // namespace

// refine_eval [shape] [goal_reward_m ...]; shape: default | long (H 12) | wide (w 7, b 6).
int main(int argc, char** argv) {
  const mdptrack::model::ModelParams p = mdptrack::model::Table1Params();
  table::TableView view;
  if (table::Load(mdptrack::tables::Table1Blob(), mdptrack::model::ModelHash(p), &view) !=
      table::TableStatus::kOk) {
    return 1;
  }
  const std::string shape = argc > 1 ? argv[1] : "default";
  std::vector<double> goals{-1.0};
  for (int i = 2; i < argc; ++i) goals.push_back(std::atof(argv[i]));
  if (argc < 3) goals = {-1.0, 10.0 * p.c_max_mm / 1000.0};
  if (shape == "long") return Run<refine::StaticCorridorRefiner<12, 5, 4, 2>>(p, view, goals);
  if (shape == "wide") return Run<refine::StaticCorridorRefiner<8, 7, 6, 2>>(p, view, goals);
  if (shape == "short") return Run<refine::StaticCorridorRefiner<4, 5, 4, 2>>(p, view, goals);
  return Run<refine::StaticCorridorRefiner<>>(p, view, goals);
}
