#pragma once
/// Controllers by name, for `mdptrack sim` and `mdptrack guide`.
///
/// REGISTRATION POINT for the lib/ controllers: RegisterLibControllers() in registry.cpp is
/// where `lookup-fx` (lib/table + lib/frame + lib/estimate), `online` (lib/tracker with
/// lib/refine) and `online-ref` (the Tracker's double twin) are added, each with one
/// registry.Add(...) call; nothing else in sim/ or guide/ needs to change. The sim's
/// Table II regression test picks every registered controller up by name.

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "config/model_config.hpp"
#include "sim/controller.hpp"
#include "sim/oracle.hpp"
#include "sim/policy.hpp"

namespace mdptrack::sim {

/// What a factory may draw on.
struct ControllerContext {
  std::shared_ptr<const DoublePolicy> policy;  ///< Null when no policy file was found.
  std::filesystem::path tables_path;           ///< Packed table set (lib/table format).
  std::filesystem::path config_path;           ///< Model config JSON.
  /// The sensor's stated noise from that config (obs_sigma_m); the lib/ Tracker and its
  /// twin take it (config::ApplySensorNoise). Not given: learned from the default prior.
  config::SensorNoise sensor_noise;
  OracleOptions oracle;
};

/// Kinds of controller, for reports and for gap_closed.
enum class ControllerRole : uint8_t { kMdp, kBaseline, kOracle };

/// A factory returns nullptr and sets *why when it cannot build (e.g. no policy).
using ControllerFactory =
    std::function<std::unique_ptr<Controller>(const ControllerContext&, std::string* why)>;

struct ControllerEntry {
  std::string name;
  ControllerRole role;
  std::string description;
  ControllerFactory factory;
};

class ControllerRegistry {
 public:
  /// Adds or replaces the entry of that name.
  void Add(ControllerEntry entry);
  [[nodiscard]] const ControllerEntry* Find(const std::string& name) const;
  [[nodiscard]] const std::vector<ControllerEntry>& entries() const { return entries_; }
  /// Builds a controller; nullptr with *why set when unknown or unavailable.
  [[nodiscard]] std::unique_ptr<Controller> Make(const std::string& name,
                                                 const ControllerContext& ctx,
                                                 std::string* why) const;

 private:
  std::vector<ControllerEntry> entries_;
};

/// The registry with every controller of this build: lookup (double reference), rafi,
/// heuristic, lgvf, l1, npfg, oracle, and whatever RegisterLibControllers adds.
[[nodiscard]] const ControllerRegistry& DefaultRegistry();

/// The baselines of gap_closed: rafi, heuristic, lgvf, l1, npfg.
[[nodiscard]] const std::vector<std::string>& BaselineNames();

/// A baseline flown with its other estimator: rafi and heuristic (finite difference by
/// default) as "rafi-kf" and "heuristic-kf" with the Kalman filter, lgvf and l1 (Kalman by
/// default) as "lgvf-fd" and "l1-fd" with the finite difference.
struct BaselineVariant {
  std::string baseline;
  std::string variant;
};
[[nodiscard]] const std::vector<BaselineVariant>& BaselineVariants();

/// DefaultRegistry() plus the BaselineVariants() (for the noise sweep, which gives every
/// baseline the better of its two estimators at each noise level).
[[nodiscard]] const ControllerRegistry& RegistryWithBaselineVariants();

}  // namespace mdptrack::sim
