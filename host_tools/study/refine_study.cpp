// refine_study: closed-loop study of online-refinement variants against the lookup, in the
// project's simulator (same scenarios, observation streams, estimator and metrics as
// `mdptrack sim`). It answers "which refinement, with which terminal value?" with numbers
// (RMSE differences against the lookup, per scenario and seed set).
//
//   mdptrack solve --config tables/configs/table1.json --out build/host/table1.policy
//   build/host/bin/refine_study --policy build/host/table1.policy --seeds 20
//       --variant corridor corridor-value expectimax-value rollout   (one line)
//
// Variants (all use the lib/ Tracker's Kalman estimator twin and the same outside-grid rule
// as the lookup: turn toward the target):
//   corridor          the double reference of lib/refine (paper Fig. 5: goal reward G,
//                     exit value r / (1 - gamma)), with the shape / gate / G options below.
//   corridor-value    the same corridor, exits and goal layer valued by the coarse solution's
//                     V (interpolated; G = 0).
//   expectimax-value  depth-D expectimax over the paper's model at the continuous state
//                     (intended-heading motion, heading noise p), interpolated coarse V at
//                     the leaves.
//   rollout           each first action, then the lookup policy for K steps on the
//                     deterministic expected motion at the continuous speed.
// V is interpolated bilinearly in position, linearly in heading and in target speed. The
// --value-* options degrade V (subsampling, quantisation) to ask what a flash copy would need.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "config/default_paths.hpp"
#include "mdptrack/estimate/estimate_types.hpp"
#include "reference/corridor_reference.hpp"
#include "reference/cv_kalman_reference.hpp"
#include "reference/motion_trend_reference.hpp"
#include "sim/batch.hpp"
#include "sim/policy.hpp"
#include "sim/registry.hpp"
#include "solve/policy_file.hpp"

namespace {

using namespace mdptrack;
using sim::Vec2;

struct StudyOptions {
  std::string policy_path;
  std::vector<std::string> variants;
  std::vector<std::string> scenarios = {"straight1.3", "straight4.0", "straight11.0",
                                        "cycloid",     "arrowhead",   "zigzag"};
  int32_t seeds = 20;
  uint64_t first_seed = 1;
  int32_t jobs = 2;
  // corridor
  int32_t horizon_steps = refine::kDefaultCorridorShape.horizon_steps;
  int32_t half_width_cells = refine::kDefaultCorridorShape.half_width_cells;
  int32_t half_band_headings = refine::kDefaultCorridorShape.half_band_headings;
  int32_t fine_cell_mm = 3000;
  double gate_m_s = -1.0;  // < 0: DefaultCorridorConfig's gate
  double goal_m = -1.0;    // < 0: DefaultCorridorConfig's goal reward
  // expectimax / rollout
  int32_t depth = 2;
  int32_t rollout_steps = 30;
  int32_t rollout_samples = 1;  // > 1: heading noise p sampled (common random numbers)
  int32_t rollout_squared = 0;  // 1: reward -d^2 instead of C_max - d
  // hybrid: expectimax-value at or below this speed, rollout above
  double hybrid_speed_m_s = 9.0;
  // expectimax-value only within this range of the target (0: everywhere); lookup outside
  double value_range_m = 0.0;
  // rollout: plain lookup for speeds in [lookup_band_lo, lookup_band_hi)
  double lookup_band_lo_m_s = 0.0;
  double lookup_band_hi_m_s = 0.0;
  // maneuver gate: plain lookup while the estimated course changed by more than this over
  // the last maneuver_steps steps (0: off)
  double maneuver_deg = 0.0;
  int32_t maneuver_steps = 3;
  int32_t course_steps = 0;  // window of the course rule (0: maneuver_steps)
  // speed gate on acceleration: plain lookup while |v_k - v_(k-maneuver_steps)| exceeds this
  double accel_m_s = 0.0;
  // 1: while gated (maneuver / acceleration), use the corridor instead of the plain lookup
  int32_t gated_corridor = 0;
  // 1: rollouts start from the nearest heading index (what lib/ sees), not the exact heading
  int32_t rollout_snap_heading = 0;
  // value degradation
  int32_t value_stride_xy = 1;
  int32_t value_stride_heading = 1;
  int32_t value_bits = 0;  // 0: double
};

/// The coarse solution's V, interpolated at continuous states.
class CoarseValue {
 public:
  CoarseValue(std::shared_ptr<const solve::PolicySet> set) : set_(std::move(set)) {}

  [[nodiscard]] const model::ModelParams& params() const { return set_->params; }
  [[nodiscard]] double heading_step_rad() const {
    return 2.0 * std::numbers::pi / params().heading_count;
  }

  /// V(x, y, heading angle, speed), metres.
  [[nodiscard]] double Value(double x_m, double y_m, double heading_rad, double v_m_s) const {
    const model::ModelParams& p = params();
    const int32_t speeds = p.target_speed_count;
    const auto speed_m_s = [&](int32_t i) { return p.target_speed_mm_s[Idx(i)] / 1000.0; };
    const double v = std::clamp(v_m_s, speed_m_s(0), speed_m_s(speeds - 1));
    int32_t s0 = 0;
    while (s0 + 1 < speeds - 1 && speed_m_s(s0 + 1) <= v) ++s0;
    const double fs =
        std::clamp((v - speed_m_s(s0)) / (speed_m_s(s0 + 1) - speed_m_s(s0)), 0.0, 1.0);
    const int32_t m = p.heading_count;
    double fk = std::fmod(heading_rad / heading_step_rad(), static_cast<double>(m));
    if (fk < 0.0) fk += m;
    const auto k0 = static_cast<int32_t>(std::floor(fk)) % m;
    const int32_t k1 = (k0 + 1) % m;
    const double fh = fk - std::floor(fk);
    const double cell_m = p.cell_mm / 1000.0;
    const double gx =
        std::clamp(x_m / cell_m + (p.grid_vertices_x - 1) / 2, 0.0, p.grid_vertices_x - 1.0);
    const double gy =
        std::clamp(y_m / cell_m + (p.grid_vertices_y - 1) / 2, 0.0, p.grid_vertices_y - 1.0);
    const int32_t ix = std::min(static_cast<int32_t>(gx), p.grid_vertices_x - 2);
    const int32_t iy = std::min(static_cast<int32_t>(gy), p.grid_vertices_y - 2);
    const double fx = gx - ix;
    const double fy = gy - iy;
    const auto plane = [&](int32_t s, int32_t k) {
      const std::vector<double>& val = set_->speeds[Idx(s)].value;
      const auto at = [&](int32_t a, int32_t b) { return val[model::StateIndex(p, a, b, k)]; };
      return (1 - fx) * (1 - fy) * at(ix, iy) + fx * (1 - fy) * at(ix + 1, iy) +
             (1 - fx) * fy * at(ix, iy + 1) + fx * fy * at(ix + 1, iy + 1);
    };
    const double low = (1 - fh) * plane(s0, k0) + fh * plane(s0, k1);
    const double high = (1 - fh) * plane(s0 + 1, k0) + fh * plane(s0 + 1, k1);
    return (1 - fs) * low + fs * high;
  }

  /// The lookup action at the nearest vertex, heading and table speed.
  [[nodiscard]] int32_t Lookup(double x_m, double y_m, double heading_rad, double v_m_s) const {
    const model::ModelParams& p = params();
    const double cell_m = p.cell_mm / 1000.0;
    const auto index = [&](double pos_m, int32_t n) {
      return std::clamp(static_cast<int32_t>(std::lround(pos_m / cell_m)) + (n - 1) / 2, 0, n - 1);
    };
    const int32_t m = p.heading_count;
    int32_t k = static_cast<int32_t>(std::lround(heading_rad / heading_step_rad())) % m;
    if (k < 0) k += m;
    int32_t best = 0;
    for (int32_t i = 1; i < p.target_speed_count; ++i) {
      if (std::fabs(v_m_s - p.target_speed_mm_s[Idx(i)] / 1000.0) <
          std::fabs(v_m_s - p.target_speed_mm_s[Idx(best)] / 1000.0)) {
        best = i;
      }
    }
    return set_->speeds[Idx(best)].action[model::StateIndex(p, index(x_m, p.grid_vertices_x),
                                                            index(y_m, p.grid_vertices_y), k)];
  }

  [[nodiscard]] const solve::PolicySet& set() const { return *set_; }

 private:
  static size_t Idx(int32_t i) { return static_cast<size_t>(i); }
  std::shared_ptr<const solve::PolicySet> set_;
};

/// Replaces every V by its reconstruction from a subsampled, quantised copy (multilinear
/// between the kept vertices and headings; per-speed uniform quantiser over [min, max]).
void DegradeValues(solve::PolicySet& set, int32_t stride_xy, int32_t stride_heading, int32_t bits) {
  const model::ModelParams& p = set.params;
  const int32_t nx = p.grid_vertices_x;
  const int32_t ny = p.grid_vertices_y;
  const int32_t m = p.heading_count;
  for (solve::SpeedSolution& s : set.speeds) {
    const std::vector<double> src = s.value;
    const auto [lo_it, hi_it] = std::minmax_element(src.begin(), src.end());
    const double lo = *lo_it;
    const double step = bits > 0 ? (*hi_it - lo) / ((1 << bits) - 1) : 0.0;
    const auto quantise = [&](double v) {
      return step > 0.0 ? lo + std::round((v - lo) / step) * step : v;
    };
    // Kept coordinates: multiples of the stride from the centre vertex, plus the edges.
    const auto bracket = [&](int32_t i, int32_t n, int32_t& a, int32_t& b, double& f) {
      const int32_t c = (n - 1) / 2;
      a = c + static_cast<int32_t>(std::floor(static_cast<double>(i - c) / stride_xy)) * stride_xy;
      b = a + stride_xy;
      a = std::max(a, 0);
      b = std::min(b, n - 1);
      f = b == a ? 0.0 : static_cast<double>(i - a) / (b - a);
    };
    for (int32_t k = 0; k < m; ++k) {
      const int32_t k0 = k / stride_heading * stride_heading;
      const int32_t k1 = (k0 + stride_heading) % m;
      const double fk = static_cast<double>(k - k0) / stride_heading;
      for (int32_t iy = 0; iy < ny; ++iy) {
        for (int32_t ix = 0; ix < nx; ++ix) {
          int32_t ax = 0, bx = 0, ay = 0, by = 0;
          double fx = 0.0, fy = 0.0;
          bracket(ix, nx, ax, bx, fx);
          bracket(iy, ny, ay, by, fy);
          const auto at = [&](int32_t a, int32_t b, int32_t kk) {
            return quantise(src[model::StateIndex(p, a, b, kk)]);
          };
          const auto bilinear = [&](int32_t kk) {
            return (1 - fx) * (1 - fy) * at(ax, ay, kk) + fx * (1 - fy) * at(bx, ay, kk) +
                   (1 - fx) * fy * at(ax, by, kk) + fx * fy * at(bx, by, kk);
          };
          s.value[model::StateIndex(p, ix, iy, k)] = (1 - fk) * bilinear(k0) + fk * bilinear(k1);
        }
      }
    }
  }
}

enum class Variant {
  kCorridor,
  kCorridorValue,
  kExpectimaxValue,
  kRollout,
  kHybrid,
  kCorridorRollout
};

/// The speed gate (--accel over --maneuver-steps) as the Tracker's trend computes it, no lead.
reference::MotionTrendReferenceConfig SpeedGateConfig(const StudyOptions& options) {
  reference::MotionTrendReferenceConfig config;
  config.window_steps = options.maneuver_steps;
  config.band_m_s = options.accel_m_s;
  return config;
}

/// One study controller: estimate, target-frame state, then the variant's decision.
class StudyController : public sim::Controller {
 public:
  StudyController(Variant variant, std::string name, std::shared_ptr<const CoarseValue> value,
                  const StudyOptions& options)
      : variant_(variant),
        name_(std::move(name)),
        value_(std::move(value)),
        options_(options),
        estimator_(estimate::DefaultConfig()),
        speed_trend_(SpeedGateConfig(options)) {}

  [[nodiscard]] std::string Name() const override { return name_; }

  void Reset(const sim::ControllerSetup&) override {
    estimate::EstimatorConfig config = estimate::DefaultConfig();
    config.step_ms = value_->params().step_ms;
    estimator_ = reference::CvKalmanReference(config);
    courses_.clear();
    speed_trend_.Reset();
  }

  [[nodiscard]] double Decide(const sim::StepInput& in) override {
    const reference::TargetEstimateReference e = estimator_.Step(in.obs_m);
    if (!e.valid) return 0.0;
    const model::ModelParams& p = value_->params();
    const double step_rad = value_->heading_step_rad();
    const Vec2 d = in.uav_position_m - e.position_m;
    const double c = std::cos(e.course_rad);
    const double s = std::sin(e.course_rad);
    const double x_m = c * d.x + s * d.y;
    const double y_m = -s * d.x + c * d.y;
    const double heading_rad = in.uav_heading_rad - e.course_rad;
    courses_.push_back(e.course_rad);
    // The Tracker's speed-change rule, over maneuver_steps with the band accel_m_s.
    const bool speed_changed = speed_trend_.PushAndRead(e).speed_changed;
    bool maneuvering = false;
    if (options_.maneuver_deg > 0.0) {
      const size_t n = courses_.size();
      const auto back = static_cast<size_t>(options_.course_steps > 0 ? options_.course_steps
                                                                      : options_.maneuver_steps);
      if (n > back) {
        const double change = std::fabs(sim::WrapPi(courses_[n - 1] - courses_[n - 1 - back]));
        maneuvering = change > options_.maneuver_deg * std::numbers::pi / 180.0;
      }
    }
    if (options_.accel_m_s > 0.0 && speed_changed) maneuvering = true;
    const double half_m = (p.grid_vertices_x - 1) / 2 * p.cell_mm / 1000.0;
    if (std::fabs(x_m) > half_m || std::fabs(y_m) > half_m) {
      const Vec2 to = e.position_m - in.uav_position_m;
      return std::round(sim::WrapPi(std::atan2(to.y, to.x) - in.uav_heading_rad) / step_rad) *
             step_rad;
    }
    int32_t action = 0;
    if (maneuvering) {
      if (options_.gated_corridor) return Corridor(x_m, y_m, heading_rad, e.speed_m_s) * step_rad;
      return value_->Lookup(x_m, y_m, heading_rad, e.speed_m_s) * step_rad;
    }
    switch (variant_) {
      case Variant::kCorridor:
      case Variant::kCorridorValue:
        action = Corridor(x_m, y_m, heading_rad, e.speed_m_s);
        break;
      case Variant::kCorridorRollout:
        action = e.speed_m_s > options_.hybrid_speed_m_s
                     ? Rollout(x_m, y_m, heading_rad, e.speed_m_s)
                     : Corridor(x_m, y_m, heading_rad, e.speed_m_s);
        break;
      case Variant::kHybrid:
        if (e.speed_m_s > options_.hybrid_speed_m_s) {
          action = Rollout(x_m, y_m, heading_rad, e.speed_m_s);
          break;
        }
        [[fallthrough]];
      case Variant::kExpectimaxValue: {
        if (options_.value_range_m > 0.0 &&
            (std::fabs(x_m) > options_.value_range_m || std::fabs(y_m) > options_.value_range_m)) {
          action = value_->Lookup(x_m, y_m, heading_rad, e.speed_m_s);
          break;
        }
        double best = -1e300;
        for (const int32_t a : ActionOrder()) {
          const double q = ExpectimaxQ(x_m, y_m, heading_rad, e.speed_m_s, a, options_.depth);
          if (q > best + 1e-9) {
            best = q;
            action = a;
          }
        }
        break;
      }
      case Variant::kRollout:
        action =
            e.speed_m_s >= options_.lookup_band_lo_m_s && e.speed_m_s < options_.lookup_band_hi_m_s
                ? value_->Lookup(x_m, y_m, heading_rad, e.speed_m_s)
                : Rollout(x_m, y_m, heading_rad, e.speed_m_s);
        break;
    }
    return action * step_rad;
  }

 private:
  [[nodiscard]] std::vector<int32_t> ActionOrder() const {
    std::vector<int32_t> order{0};
    for (int32_t mag = 1; mag <= model::MaxActionSteps(value_->params()); ++mag) {
      order.push_back(mag);
      order.push_back(-mag);
    }
    return order;
  }

  [[nodiscard]] int32_t Corridor(double x_m, double y_m, double heading_rad, double v_m_s) const {
    const model::ModelParams& p = value_->params();
    const solve::PolicySet& set = value_->set();
    const reference::LookupCallback lookup = [&set](int32_t si, int32_t ix, int32_t iy, int32_t h) {
      return int32_t{
          set.speeds[static_cast<size_t>(si)].action[model::StateIndex(set.params, ix, iy, h)]};
    };
    refine::CorridorConfig config = refine::DefaultCorridorConfig(p);
    config.fine_cell_mm = options_.fine_cell_mm;
    if (options_.gate_m_s >= 0.0) {
      config.refine_max_speed_q16 = static_cast<int32_t>(std::lround(options_.gate_m_s * 65536.0));
    }
    if (options_.goal_m >= 0.0) {
      config.goal_reward_q16 = static_cast<int32_t>(std::lround(options_.goal_m * 65536.0));
    }
    const refine::CorridorShape shape{options_.horizon_steps, options_.half_width_cells,
                                      options_.half_band_headings, model::MaxActionSteps(p)};
    const int32_t m = p.heading_count;
    int32_t k = static_cast<int32_t>(std::lround(heading_rad / value_->heading_step_rad())) % m;
    if (k < 0) k += m;
    const reference::CorridorReferenceInput input{x_m, y_m, k, v_m_s};
    if (variant_ != Variant::kCorridorValue) {
      return reference::CorridorReference(p, config, shape, input, lookup).action;
    }
    if (options_.goal_m < 0.0) config.goal_reward_q16 = 0;
    const CoarseValue& value = *value_;
    const reference::TerminalValueFn terminal = [&value](double tx, double ty, int32_t heading,
                                                         double v) {
      return value.Value(tx, ty, heading * value.heading_step_rad(), v);
    };
    return reference::CorridorReference(p, config, shape, input, lookup, &terminal).action;
  }

  // Q of action a at a continuous state: the paper's model (move along the intended heading,
  // then heading noise p / (1-p)/2), value at depth 0 from the coarse V.
  [[nodiscard]] double ExpectimaxQ(double x_m, double y_m, double heading_rad, double v_m_s,
                                   int32_t a, int32_t depth) const {
    const model::ModelParams& p = value_->params();
    const double step_rad = value_->heading_step_rad();
    const double u_m = p.uav_speed_mm_s / 1000.0 * p.step_ms / 1000.0;
    const double v_m = v_m_s * p.step_ms / 1000.0;
    const double keep = p.heading_keep_ppm / 1e6;
    const double intended = heading_rad + a * step_rad;
    const double nx = x_m + u_m * std::cos(intended) - v_m;
    const double ny = y_m + u_m * std::sin(intended);
    double expected = 0.0;
    for (int32_t noise = -1; noise <= 1; ++noise) {
      const double probability = noise == 0 ? keep : (1.0 - keep) / 2.0;
      const double next_heading = intended + noise * step_rad;
      double v = 0.0;
      if (depth <= 1) {
        v = value_->Value(nx, ny, next_heading, v_m_s);
      } else {
        v = -1e300;
        for (const int32_t b : ActionOrder()) {
          v = std::max(v, ExpectimaxQ(nx, ny, next_heading, v_m_s, b, depth - 1));
        }
      }
      expected += probability * v;
    }
    return p.c_max_mm / 1000.0 - std::hypot(x_m, y_m) + p.discount_ppm / 1e6 * expected;
  }

  [[nodiscard]] int32_t Rollout(double x0_m, double y0_m, double heading0_rad, double v_m_s) const {
    const model::ModelParams& p = value_->params();
    const double step_rad = value_->heading_step_rad();
    const double u_m = p.uav_speed_mm_s / 1000.0 * p.step_ms / 1000.0;
    const double v_m = v_m_s * p.step_ms / 1000.0;
    const double gamma = p.discount_ppm / 1e6;
    const int32_t lookup_action = value_->Lookup(x0_m, y0_m, heading0_rad, v_m_s);
    double best = -1e300;
    int32_t best_action = lookup_action;
    std::vector<int32_t> order{lookup_action};
    for (const int32_t a : ActionOrder()) order.push_back(a);
    const double keep = p.heading_keep_ppm / 1e6;
    const int32_t samples = std::max(options_.rollout_samples, 1);
    for (const int32_t a : order) {
      double q = 0.0;
      uint32_t rng = 12345U;  // the same noise sequences for every first action
      for (int32_t sample = 0; sample < samples; ++sample) {
        double x = x0_m;
        double y = y0_m;
        double heading =
            (options_.rollout_snap_heading ? std::round(heading0_rad / step_rad) * step_rad
                                           : heading0_rad) +
            a * step_rad;
        double discount = 1.0;
        for (int32_t t = 0; t < options_.rollout_steps; ++t) {
          x += u_m * std::cos(heading) - v_m;
          y += u_m * std::sin(heading);
          const double dist = std::hypot(x, y);
          q += discount * (options_.rollout_squared ? -dist * dist : p.c_max_mm / 1000.0 - dist);
          discount *= gamma;
          if (samples > 1) {
            rng = rng * 1664525U + 1013904223U;
            const double r = (rng >> 8) / 16777216.0;
            if (r >= keep) heading += (r < keep + (1.0 - keep) / 2.0 ? 1 : -1) * step_rad;
          }
          heading += value_->Lookup(x, y, heading, v_m_s) * step_rad;
        }
      }
      if (q > best + 1e-9) {
        best = q;
        best_action = a;
      }
    }
    return best_action;
  }

  Variant variant_;
  std::string name_;
  std::shared_ptr<const CoarseValue> value_;
  StudyOptions options_;
  reference::CvKalmanReference estimator_;
  reference::MotionTrendReference speed_trend_;  ///< Only its speed-change test is used.
  std::vector<double> courses_;
};

int Run(const StudyOptions& o) {
  std::string error;
  std::optional<solve::PolicySet> set = solve::ReadPolicyFile(o.policy_path, &error);
  if (!set) {
    std::fprintf(stderr, "refine_study: %s\n", error.c_str());
    return 2;
  }
  if (o.value_stride_xy > 1 || o.value_stride_heading > 1 || o.value_bits > 0) {
    DegradeValues(*set, o.value_stride_xy, o.value_stride_heading, o.value_bits);
  }
  auto value = std::make_shared<const CoarseValue>(
      std::make_shared<const solve::PolicySet>(std::move(*set)));

  sim::ControllerRegistry registry = sim::DefaultRegistry();
  const std::vector<std::pair<std::string, Variant>> names = {
      {"corridor", Variant::kCorridor},
      {"corridor-value", Variant::kCorridorValue},
      {"expectimax-value", Variant::kExpectimaxValue},
      {"rollout", Variant::kRollout},
      {"hybrid", Variant::kHybrid},
      {"corridor-rollout", Variant::kCorridorRollout}};
  for (const auto& [name, variant] : names) {
    registry.Add({name, sim::ControllerRole::kMdp, "refine_study variant",
                  [name, variant, value, o](const sim::ControllerContext&, std::string*) {
                    return std::make_unique<StudyController>(variant, name, value, o);
                  }});
  }
  sim::ControllerContext ctx;
  sim::PolicyLoadResult lookup_policy = sim::LoadPolicy(sim::DefaultPolicyPath());
  if (lookup_policy.policy) {
    ctx.policy = std::make_shared<const sim::DoublePolicy>(std::move(*lookup_policy.policy));
  }
  ctx.tables_path = config::DefaultTablePath();
  ctx.config_path = config::DefaultConfigPath();
  sim::BatchOptions b;
  b.scenarios = o.scenarios;
  b.controllers = {"lookup-fx", "online"};
  for (const std::string& v : o.variants) b.controllers.push_back(v);
  b.seeds = o.seeds;
  b.first_seed = o.first_seed;
  b.context = ctx;
  b.jobs = o.jobs;
  b.keep_first_run = false;
  const sim::BatchResult r = sim::RunBatch(b, registry);
  if (!r.error.empty()) {
    std::fprintf(stderr, "refine_study: %s\n", r.error.c_str());
    return 2;
  }
  std::printf("%s", sim::FormatTable(r).c_str());
  // Paired comparison with the lookup (same observation stream per seed).
  for (const sim::CellResult& cell : r.cells) {
    const sim::CellResult* base = r.Find(cell.scenario, "lookup-fx");
    if (cell.controller == "lookup-fx" || base == nullptr) continue;
    int32_t wins = 0;
    for (size_t i = 0; i < cell.per_seed.size() && i < base->per_seed.size(); ++i) {
      if (cell.per_seed[i].rmse_m < base->per_seed[i].rmse_m) ++wins;
    }
    std::printf("vs_lookup_%s_%s: %+.2f m, lower on %d of %zu seeds\n", cell.controller.c_str(),
                cell.scenario.c_str(), cell.rmse_m.mean - base->rmse_m.mean, wins,
                cell.per_seed.size());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  StudyOptions o;
  CLI::App app{"Closed-loop study of online-refinement variants (see lib/refine/README.md)"};
  app.add_option("--policy", o.policy_path, "policy file with values, from `mdptrack solve`")
      ->required();
  app.add_option("--variant", o.variants,
                 "corridor corridor-value expectimax-value rollout (lookup-fx and online always "
                 "run)");
  app.add_option("--scenario", o.scenarios, "scenarios (default: the six of `sim --paper`)");
  app.add_option("--seeds", o.seeds, "runs per scenario and controller")
      ->check(CLI::Range(1, 1000));
  app.add_option("--seed", o.first_seed, "first seed");
  app.add_option("--jobs", o.jobs, "worker threads")->check(CLI::Range(1, 64));
  app.add_option("--horizon", o.horizon_steps, "corridor layers H")->check(CLI::Range(1, 64));
  app.add_option("--half-width", o.half_width_cells, "corridor half width w, fine cells")
      ->check(CLI::Range(1, 32));
  app.add_option("--half-band", o.half_band_headings, "corridor heading half band b")
      ->check(CLI::Range(1, 32));
  app.add_option("--fine-cell-mm", o.fine_cell_mm, "fine cell, mm")->check(CLI::Range(500, 12000));
  app.add_option("--gate", o.gate_m_s, "speed gate, m/s (0: none; default: DefaultCorridorConfig)");
  app.add_option("--goal", o.goal_m,
                 "goal reward G, m (default: DefaultCorridorConfig; 0 for -value)");
  app.add_option("--depth", o.depth, "expectimax depth")->check(CLI::Range(1, 4));
  app.add_option("--rollout-steps", o.rollout_steps, "rollout length K")->check(CLI::Range(1, 200));
  app.add_option("--rollout-samples", o.rollout_samples, "rollout noise samples (1: none)")
      ->check(CLI::Range(1, 256));
  app.add_option("--rollout-squared", o.rollout_squared,
                 "rollout reward -d^2 (1) or C_max - d (0)");
  app.add_option("--hybrid-speed", o.hybrid_speed_m_s, "hybrid: rollout above this speed, m/s");
  app.add_option("--value-range", o.value_range_m, "expectimax only within +-R m (0: all)");
  app.add_option("--lookup-band-lo", o.lookup_band_lo_m_s, "rollout: lookup from this speed");
  app.add_option("--lookup-band-hi", o.lookup_band_hi_m_s, "rollout: ... to this speed");
  app.add_option("--maneuver-deg", o.maneuver_deg, "lookup while the course changes > deg");
  app.add_option("--accel", o.accel_m_s, "lookup while the speed changed by more than this, m/s");
  app.add_option("--gated-corridor", o.gated_corridor, "1: corridor (not lookup) while gated");
  app.add_option("--rollout-snap-heading", o.rollout_snap_heading, "1: start at nearest heading");
  app.add_option("--course-steps", o.course_steps,
                 "window of the course rule (0: --maneuver-steps)");
  app.add_option("--maneuver-steps", o.maneuver_steps, "... over this many steps");
  app.add_option("--value-stride-xy", o.value_stride_xy, "keep every n-th vertex of V")
      ->check(CLI::Range(1, 8));
  app.add_option("--value-stride-heading", o.value_stride_heading, "keep every n-th heading of V")
      ->check(CLI::Range(1, 8));
  app.add_option("--value-bits", o.value_bits, "quantise V to n bits per speed (0: double)")
      ->check(CLI::Range(0, 16));
  CLI11_PARSE(app, argc, argv);
  return Run(o);
}
