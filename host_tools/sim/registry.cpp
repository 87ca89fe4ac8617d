#include "sim/registry.hpp"

#include "sim/baselines.hpp"
#include "sim/lib_tracker.hpp"
#include "sim/reference_tracker.hpp"

namespace mdptrack::sim {
namespace {

template <typename T>
ControllerFactory Simple() {
  return [](const ControllerContext&, std::string*) { return std::make_unique<T>(); };
}

/// The lib/ Tracker's double twin on ctx.policy: `lookup` (the twin of `lookup-fx`) and
/// `online-ref` (the twin of `online`).
ControllerFactory ReferenceTracker(const char* name, reference::TrackerReferenceMode mode) {
  return [name, mode](const ControllerContext& ctx,
                      std::string* why) -> std::unique_ptr<Controller> {
    if (!ctx.policy) {
      if (why) {
        *why = std::string(name) +
               " needs a policy (--policy FILE from `mdptrack solve`, or the committed table)";
      }
      return nullptr;
    }
    return std::make_unique<ReferenceTrackerController>(ctx.policy, name, mode, ctx.sensor_noise);
  };
}

void RegisterBuiltinControllers(ControllerRegistry& reg) {
  reg.Add({"lookup", ControllerRole::kMdp,
           "offline policy, double reference: Kalman estimate, nearest vertex/heading/speed",
           ReferenceTracker("lookup", reference::TrackerReferenceMode::kLookup)});
  reg.Add({"rafi", ControllerRole::kBaseline, "Rafi et al.: tangent to the R_min orbit",
           Simple<RafiController>()});
  reg.Add({"heuristic", ControllerRole::kBaseline,
           "paper's heuristic: next position closest to R_min", Simple<HeuristicController>()});
  reg.Add({"lgvf", ControllerRole::kBaseline, "Lyapunov guidance vector field, moving target",
           Simple<LgvfController>()});
  reg.Add({"l1", ControllerRole::kBaseline, "L1 loiter around the moving target",
           Simple<L1Controller>()});
  reg.Add({"npfg", ControllerRole::kBaseline,
           "nonlinear path following guidance (PX4 NPFG idea) on the orbit around the target",
           Simple<NpfgController>()});
  reg.Add({"oracle", ControllerRole::kOracle, "beam search on the true future (floor)",
           [](const ControllerContext& ctx, std::string*) -> std::unique_ptr<Controller> {
             return std::make_unique<OracleController>(ctx.oracle);
           }});
}

/// The fixed-point lib/ Tracker, compiled for the host: `lookup-fx` (table lookup only) and
/// `online` (lookup refined online by rollouts, the Tracker's default), both on the packed table
/// at ctx.tables_path.
ControllerFactory LibTracker(const char* name, tracker::ControllerMode mode) {
  return
      [name, mode](const ControllerContext& ctx, std::string* why) -> std::unique_ptr<Controller> {
        std::string error;
        std::vector<uint8_t> blob = ReadTableBlob(ctx.tables_path.string(), &error);
        if (blob.empty()) {
          if (why) *why = error;
          return nullptr;
        }
        auto controller =
            std::make_unique<LibTrackerController>(name, mode, std::move(blob), ctx.sensor_noise);
        if (!controller->ok()) {
          if (why) *why = controller->error();
          return nullptr;
        }
        return controller;
      };
}

/// Controllers added here appear in `mdptrack sim`, `mdptrack guide --controller` and the
/// Table II regression without further edits.
void RegisterLibControllers(ControllerRegistry& reg) {
  reg.Add({"online-ref", ControllerRole::kMdp,
           "double twin of online: the rollouts' double reference, with the trend and lead",
           ReferenceTracker("online-ref", reference::TrackerReferenceMode::kOnline)});
  reg.Add({"lookup-fx", ControllerRole::kMdp, "lib/ Tracker, fixed point, table lookup only",
           LibTracker("lookup-fx", tracker::ControllerMode::kLookup)});
  reg.Add({"online", ControllerRole::kMdp,
           "lib/ Tracker, fixed point, lookup refined online by rollouts, with the trend and lead",
           LibTracker("online", tracker::ControllerMode::kOnline)});
}

}  // namespace

void ControllerRegistry::Add(ControllerEntry entry) {
  for (auto& e : entries_) {
    if (e.name == entry.name) {
      e = std::move(entry);
      return;
    }
  }
  entries_.push_back(std::move(entry));
}

const ControllerEntry* ControllerRegistry::Find(const std::string& name) const {
  for (const auto& e : entries_) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

std::unique_ptr<Controller> ControllerRegistry::Make(const std::string& name,
                                                     const ControllerContext& ctx,
                                                     std::string* why) const {
  const ControllerEntry* e = Find(name);
  if (e == nullptr) {
    if (why) *why = "unknown controller '" + name + "'";
    return nullptr;
  }
  return e->factory(ctx, why);
}

namespace {

ControllerRegistry BuildDefaultRegistry() {
  ControllerRegistry r;
  RegisterBuiltinControllers(r);
  RegisterLibControllers(r);
  return r;
}

// Built during static initialisation, before main: no lazy allocation shows up inside a
// test's leak accounting.
const ControllerRegistry kDefaultRegistry = BuildDefaultRegistry();
const std::vector<std::string> kBaselineNames = {"rafi", "heuristic", "lgvf", "l1", "npfg"};
const std::vector<BaselineVariant> kBaselineVariants = {
    {"rafi", "rafi-kf"}, {"heuristic", "heuristic-kf"}, {"lgvf", "lgvf-fd"}, {"l1", "l1-fd"}};

template <typename T>
ControllerFactory WithEstimator(BaselineEstimatorKind kind) {
  return [kind](const ControllerContext&, std::string*) { return std::make_unique<T>(kind); };
}

ControllerRegistry BuildVariantRegistry() {
  ControllerRegistry r = BuildDefaultRegistry();
  constexpr auto kKalman = BaselineEstimatorKind::kKalman;
  constexpr auto kFd = BaselineEstimatorKind::kFiniteDifference;
  r.Add({"rafi-kf", ControllerRole::kBaseline, "rafi on the Kalman filter tuned to the noise",
         WithEstimator<RafiController>(kKalman)});
  r.Add({"heuristic-kf", ControllerRole::kBaseline,
         "heuristic on the Kalman filter tuned to the noise",
         WithEstimator<HeuristicController>(kKalman)});
  r.Add({"lgvf-fd", ControllerRole::kBaseline, "lgvf on the finite difference",
         WithEstimator<LgvfController>(kFd)});
  r.Add({"l1-fd", ControllerRole::kBaseline, "l1 on the finite difference",
         WithEstimator<L1Controller>(kFd)});
  return r;
}

const ControllerRegistry kVariantRegistry = BuildVariantRegistry();

}  // namespace

const std::vector<BaselineVariant>& BaselineVariants() { return kBaselineVariants; }

const ControllerRegistry& RegistryWithBaselineVariants() { return kVariantRegistry; }

const ControllerRegistry& DefaultRegistry() { return kDefaultRegistry; }

const std::vector<std::string>& BaselineNames() { return kBaselineNames; }

}  // namespace mdptrack::sim
