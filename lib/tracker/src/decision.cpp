#include "mdptrack/tracker/decision.hpp"

namespace mdptrack::tracker {
namespace {

// The corridor engine's calls, bound by the CorridorArena constructor alone: only a program
// that constructs an arena references them (and through them the corridor's code).
refine::CorridorStatus InitCorridor(refine::StaticCorridorRefiner<>& refiner,
                                    const model::ModelParams& params,
                                    const refine::CorridorConfig& config) {
  return refiner.Init(params, config);
}

refine::CorridorResult DecideCorridorStep(refine::StaticCorridorRefiner<>& refiner,
                                          const refine::CorridorInput& input,
                                          const refine::CoarseLookup& lookup) {
  return refiner.Decide(input, lookup);
}

}  // namespace

CorridorArena::CorridorArena() : init_(&InitCorridor), decide_(&DecideCorridorStep) {}

void Decision::Begin(DecisionEngine engine, int32_t lookup_action) {
  engine_ = engine;
  refined_ = false;
  action_ = lookup_action;
  lookup_action_ = lookup_action;
}

void Decision::Settle(bool engine_ok, int32_t engine_action) {
  refined_ = engine_ok;
  if (refined_) action_ = engine_action;
}

DecisionStatus ActionDecider::Init(const table::TableView& table, DecisionEngine engine,
                                   const refine::CorridorConfig& corridor_config,
                                   const refine::RolloutConfig& rollout_config,
                                   CorridorArena* corridor) {
  engine_ = DecisionEngine::kNone;
  corridor_ = nullptr;
  switch (engine) {
    case DecisionEngine::kLookup:
      break;
    case DecisionEngine::kRollout:
      if (rollout_.Init(table.params, rollout_config) != refine::RolloutStatus::kOk) {
        return DecisionStatus::kBadRolloutConfig;
      }
      break;
    case DecisionEngine::kCorridor:
      if (corridor == nullptr) return DecisionStatus::kNoCorridorArena;
      if (corridor->init_(corridor->refiner_, table.params, corridor_config) !=
          refine::CorridorStatus::kOk) {
        return DecisionStatus::kBadCorridorConfig;
      }
      corridor_ = corridor;
      break;
    case DecisionEngine::kNone:
    default:
      return DecisionStatus::kBadEngine;
  }
  table_ = table;
  engine_ = engine;
  return DecisionStatus::kOk;
}

void ActionDecider::Decide(const frame::TargetFrameState& state, const frame::GridState& grid,
                           int32_t accel_q16, const estimate::MotionCovariance& covariance,
                           Decision* decision) {
  const int32_t lookup_action =
      table::Action(table_, grid.speed_index, grid.ix, grid.iy, grid.heading);
  const refine::CoarseLookup lookup{&table::ActionOf, &table_};
  decision->Begin(engine_, lookup_action);
  // kLookup and kNone: the lookup action (Begin) is the decision.
  if (engine_ == DecisionEngine::kRollout) {
    refine::RolloutInput input;
    input.x_q16 = state.x_m.raw();
    input.y_q16 = state.y_m.raw();
    input.theta = state.theta;
    input.speed_q16 = state.speed_m_s.raw();
    input.accel_q16 = accel_q16;
    input.pos_var_q16 = covariance.p00_m2.raw();
    input.pos_vel_cov_q16 = covariance.p01_m2_s.raw();
    input.vel_var_q16 = covariance.p11_m2_s2.raw();
    input.grid = grid;  // The frame stage's grid state, not quantised again.
    decision->rollout_ = rollout_.Decide(input, lookup);
    decision->Settle(decision->rollout_.status == refine::RolloutStatus::kOk,
                     decision->rollout_.action);
  } else if (engine_ == DecisionEngine::kCorridor) {
    DecideCorridor(state, grid, lookup, decision);
  }
}

void ActionDecider::DecideCorridor(const frame::TargetFrameState& state,
                                   const frame::GridState& grid, const refine::CoarseLookup& lookup,
                                   Decision* decision) {
  // engine_ is kCorridor only with an arena: Init() sets both together, after refusing
  // kCorridor without one, and resets both first.
  refine::CorridorInput input;
  input.x_q16 = state.x_m.raw();
  input.y_q16 = state.y_m.raw();
  input.heading_index = grid.heading;
  input.speed_q16 = state.speed_m_s.raw();
  decision->corridor_ = corridor_->decide_(corridor_->refiner_, input, lookup);
  decision->Settle(decision->corridor_.status == refine::CorridorStatus::kOk,
                   decision->corridor_.action);
}

}  // namespace mdptrack::tracker
