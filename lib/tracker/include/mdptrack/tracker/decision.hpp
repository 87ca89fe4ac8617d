#pragma once
/// The decision stage: the action for one in-grid step, by the coarse table alone or by one
/// refinement engine (rollouts or corridor), chosen at Init(); the lookup action is the
/// fallback whenever the engine cannot decide.
#include <cstdint>

#include "mdptrack/estimate/estimate_types.hpp"
#include "mdptrack/frame/target_frame.hpp"
#include "mdptrack/refine/corridor.hpp"
#include "mdptrack/refine/rollout.hpp"
#include "mdptrack/table/policy_table.hpp"

namespace mdptrack::tracker {

/// Which engine decides the action.
enum class DecisionEngine : uint8_t {
  kNone = 0,      ///< No decision this step (heading held, or turning toward the target).
  kLookup = 1,    ///< The coarse table alone.
  kRollout = 2,   ///< Rollouts of the table policy (refine::RolloutRefiner).
  kCorridor = 3,  ///< The fine-grid corridor (refine::CorridorRefiner in a caller's CorridorArena).
};

/// The corridor engine (refine::StaticCorridorRefiner<>, the default corridor shape) with its
/// static arena, about 30 KB. Only the corridor engine uses it, so the decision stage does not
/// hold one: a caller that wants it gives ActionDecider::Init() one in static storage, one per
/// stage. The stage reaches the engine only through the two calls the arena binds when it is
/// constructed, so a program that constructs no CorridorArena links none of the corridor's
/// code (--gc-sections drops it: about 11 KB of flash on a Cortex-M4).
class CorridorArena {
 public:
  CorridorArena();
  CorridorArena(const CorridorArena&) = delete;
  CorridorArena& operator=(const CorridorArena&) = delete;

 private:
  friend class ActionDecider;
  using Refiner = refine::StaticCorridorRefiner<>;
  using InitCall = refine::CorridorStatus (*)(Refiner&, const model::ModelParams&,
                                              const refine::CorridorConfig&);
  using DecideCall = refine::CorridorResult (*)(Refiner&, const refine::CorridorInput&,
                                                const refine::CoarseLookup&);

  Refiner refiner_;
  InitCall init_;
  DecideCall decide_;
};

/// One step's decision: the engine that ran and what it reported. Only the report of that
/// engine can be read: rollout() and corridor() return nullptr for any other engine, so a
/// reader cannot mistake one engine's report for the other's (nor read a report left from an
/// earlier step: ActionDecider::Decide writes only the report of the engine it ran).
class Decision {
 public:
  /// kNone: no decision (action 0).
  Decision() = default;

  [[nodiscard]] DecisionEngine engine() const { return engine_; }
  /// The action to fly, heading steps: the engine's when refined(), else the lookup action.
  [[nodiscard]] int32_t action() const { return action_; }
  /// The coarse table's action at the grid state (0 for kNone).
  [[nodiscard]] int32_t lookup_action() const { return lookup_action_; }
  /// A refinement engine decided (its status was kOk).
  [[nodiscard]] bool refined() const { return refined_; }
  /// A refinement engine ran and could not decide: action() is the lookup action.
  [[nodiscard]] bool fell_back() const {
    return !refined_ &&
           (engine_ == DecisionEngine::kRollout || engine_ == DecisionEngine::kCorridor);
  }
  /// The rollouts' report, or nullptr unless engine() is kRollout.
  [[nodiscard]] const refine::RolloutResult* rollout() const {
    return engine_ == DecisionEngine::kRollout ? &rollout_ : nullptr;
  }
  /// The corridor's report, or nullptr unless engine() is kCorridor.
  [[nodiscard]] const refine::CorridorResult* corridor() const {
    return engine_ == DecisionEngine::kCorridor ? &corridor_ : nullptr;
  }

  /// Back to kNone (a step without a decision).
  void Reset() { Begin(DecisionEngine::kNone, 0); }

 private:
  friend class ActionDecider;
  /// Starts a decision of `engine`: not refined, the lookup action.
  void Begin(DecisionEngine engine, int32_t lookup_action);
  /// Ends a refinement engine's decision: its action when the engine's status was kOk.
  void Settle(bool engine_ok, int32_t engine_action);

  DecisionEngine engine_ = DecisionEngine::kNone;
  bool refined_ = false;
  int32_t action_ = 0;
  int32_t lookup_action_ = 0;
  refine::RolloutResult rollout_{};    ///< Read only through rollout().
  refine::CorridorResult corridor_{};  ///< Read only through corridor().
};

/// Why ActionDecider::Init() refused.
enum class DecisionStatus : uint8_t {
  kOk = 0,
  kBadEngine,          ///< kNone or not a DecisionEngine value.
  kNoCorridorArena,    ///< kCorridor without a CorridorArena.
  kBadCorridorConfig,  ///< The corridor refused the model or its refine::CorridorConfig.
  kBadRolloutConfig,   ///< The rollouts refused the model or their refine::RolloutConfig.
};

class ActionDecider {
 public:
  /// Binds the table (the view is copied; its blob must outlive the stage) and the engine.
  /// Only the chosen engine is configured and checked: kCorridor needs `corridor` (caller-owned,
  /// outliving the stage, used by no other stage), kRollout a valid rollout config. On
  /// failure the stage must not be used (the Tracker stays uninitialised).
  [[nodiscard]] DecisionStatus Init(const table::TableView& table, DecisionEngine engine,
                                    const refine::CorridorConfig& corridor_config,
                                    const refine::RolloutConfig& rollout_config,
                                    CorridorArena* corridor);

  /// The decision for one in-grid step (grid.in_grid and !state.q16_saturated; the caller
  /// turns toward the target otherwise), written into *decision in place (the reports are
  /// large, and the rollouts' deep stack sits below this call). accel_q16 (m/s^2 Q16) goes to
  /// the rollouts only, and so does `covariance` (the estimate's, from which the rollouts draw
  /// their start states). Needs a successful Init().
  void Decide(const frame::TargetFrameState& state, const frame::GridState& grid, int32_t accel_q16,
              const estimate::MotionCovariance& covariance, Decision* decision);

  [[nodiscard]] const table::TableView& table() const { return table_; }
  [[nodiscard]] DecisionEngine engine() const { return engine_; }

 private:
  /// The corridor's part of Decide(), a call of its own so that its report's temporary is not
  /// on the stack under the rollouts (the online mode's deep path).
  [[gnu::noinline]] void DecideCorridor(const frame::TargetFrameState& state,
                                        const frame::GridState& grid,
                                        const refine::CoarseLookup& lookup, Decision* decision);

  table::TableView table_{};
  DecisionEngine engine_ = DecisionEngine::kNone;
  CorridorArena* corridor_ = nullptr;  ///< Caller-owned, kCorridor only.
  refine::RolloutRefiner rollout_;
};

}  // namespace mdptrack::tracker
