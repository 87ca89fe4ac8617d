#include "sim/registry.hpp"

#include "sim/baselines.hpp"
#include "sim/lookup.hpp"

namespace mdptrack::sim {
namespace {

template <typename T>
ControllerFactory Simple() {
  return [](const ControllerContext&, std::string*) { return std::make_unique<T>(); };
}

void RegisterBuiltinControllers(ControllerRegistry& reg) {
  reg.Add({"lookup", ControllerRole::kMdp,
           "offline policy, double reference: Kalman estimate, nearest vertex/heading/speed",
           [](const ControllerContext& ctx, std::string* why) -> std::unique_ptr<Controller> {
             if (!ctx.policy) {
               if (why) *why = "lookup needs a policy (--policy FILE from `mdptrack solve`)";
               return nullptr;
             }
             return std::make_unique<LookupController>(ctx.policy);
           }});
  reg.Add({"rafi", ControllerRole::kBaseline, "Rafi et al.: tangent to the R_min orbit",
           Simple<RafiController>()});
  reg.Add({"heuristic", ControllerRole::kBaseline,
           "paper's heuristic: next position closest to R_min", Simple<HeuristicController>()});
  reg.Add({"lgvf", ControllerRole::kBaseline, "Lyapunov guidance vector field, moving target",
           Simple<LgvfController>()});
  reg.Add({"l1", ControllerRole::kBaseline, "L1 loiter around the moving target",
           Simple<L1Controller>()});
  reg.Add({"oracle", ControllerRole::kOracle, "beam search on the true future (floor)",
           [](const ControllerContext& ctx, std::string*) -> std::unique_ptr<Controller> {
             return std::make_unique<OracleController>(ctx.oracle);
           }});
}

/// REGISTRATION POINT: the lead adds `lookup-fx`, `online` and `online-ref` here, e.g.
///   reg.Add({"online", ControllerRole::kMdp, "...", [](const ControllerContext& ctx,
///            std::string* why) { ... }});
/// Controllers added here appear in `mdptrack sim`, `mdptrack guide --controller` and the
/// Table II regression without further edits.
void RegisterLibControllers(ControllerRegistry& reg) { static_cast<void>(reg); }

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
const std::vector<std::string> kBaselineNames = {"rafi", "heuristic", "lgvf", "l1"};

}  // namespace

const ControllerRegistry& DefaultRegistry() { return kDefaultRegistry; }

const std::vector<std::string>& BaselineNames() { return kBaselineNames; }

}  // namespace mdptrack::sim
