#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "mdptrack/model/model_params.hpp"
#include "pack/pack_command.hpp"
#include "pack/synthetic_policy.hpp"

// CppUTest last: its leak detector redefines operator new.
#include <CppUTest/TestHarness.h>

// pack refuses, before writing anything, an airframe that solve accepts but that the lib/
// Tracker cannot fly in lookup or online mode (UnservableReason), and packs every other.

using namespace mdptrack;
namespace fs = std::filesystem;

namespace {

struct PackOutcome {
  pack::PackFilesStatus status;
  std::string error;
  bool wrote;
};

PackOutcome PackToScratch(const model::ModelParams& params) {
  CHECK_TRUE(model::Validate(params) == model::ModelStatus::kOk);  // solve would accept it.
  const fs::path dir = fs::temp_directory_path() / ("mdptrack_serve_" + std::to_string(getpid()));
  fs::create_directories(dir);
  pack::PackFilesRequest request;
  request.out_bin = dir / "t.bin";
  request.policy_name = "t.policy";
  request.config_name = "(none)";
  std::vector<uint8_t> blob;
  std::string error;
  const pack::PackFilesStatus status =
      pack::PackToFiles(pack::SyntheticPolicySet(params, 7U), request, &blob, &error);
  const bool wrote = fs::exists(request.out_bin);
  std::error_code ec;
  fs::remove_all(dir, ec);
  return {status, error, wrote};
}

void CheckRefused(const model::ModelParams& params, const char* mode, const char* reason) {
  const PackOutcome o = PackToScratch(params);
  CHECK_TRUE_TEXT(o.status == pack::PackFilesStatus::kRefused, o.error.c_str());
  CHECK_FALSE(o.wrote);
  const std::string expect =
      std::string("the ") + mode + " controller cannot fly this airframe (" + reason + ")";
  CHECK_TRUE_TEXT(o.error.find(expect) != std::string::npos, o.error.c_str());
}

}  // namespace

TEST_GROUP(PackServeCheck){};

TEST(PackServeCheck, TheSmallAirframeIsPackedAndServed) {
  const PackOutcome o = PackToScratch(pack::SmallTestParams());
  CHECK_TRUE_TEXT(o.status == pack::PackFilesStatus::kOk, o.error.c_str());
  CHECK_TRUE(o.wrote);
  STRCMP_EQUAL("", pack::UnservableReason(pack::SyntheticTableBlob(pack::SmallTestParams(), 3U),
                                          pack::SmallTestParams())
                       .c_str());
}

// 9 actions (the library's kMaxActions) need at least 18 headings: with 32 both modes fly it.
TEST(PackServeCheck, NineActionsArePackedAndServed) {
  model::ModelParams p = pack::SmallTestParams();
  p.heading_count = 32;
  p.action_count = model::kMaxActions;
  const PackOutcome o = PackToScratch(p);
  CHECK_TRUE_TEXT(o.status == pack::PackFilesStatus::kOk, o.error.c_str());
}

// The online refiner works on the 256-step angle circle: a heading count that does not divide
// it (48, 12, 80) is refused.
TEST(PackServeCheck, AHeadingCountThatDoesNotDivide256IsRefused) {
  for (const int32_t headings : {12, 48, 80}) {
    model::ModelParams p = pack::SmallTestParams();
    p.heading_count = headings;
    CheckRefused(p, "online", "bad_rollout_config");
  }
}

// The rollouts' micrometre positions hold at most 100 m per step and per cell.
TEST(PackServeCheck, MoreThan100mPerStepIsRefused) {
  model::ModelParams p = pack::SmallTestParams();
  p.uav_speed_mm_s = 60000;
  p.step_ms = 2000;  // 120 m per step.
  CheckRefused(p, "online", "bad_rollout_config");
}

// The Kalman filter's process noise over a 5 s step leaves its Q16 range: every controller
// (lookup first) is refused.
TEST(PackServeCheck, AStepTheEstimatorCannotHoldIsRefused) {
  model::ModelParams p = pack::SmallTestParams();
  p.step_ms = 5000;
  CheckRefused(p, "lookup", "bad_estimator_config");
}

TEST(PackServeCheck, ACellAbove100mIsRefused) {
  model::ModelParams p = pack::SmallTestParams();
  p.cell_mm = 150000;
  CheckRefused(p, "online", "bad_rollout_config");
}

// A sensor range above 10 km could overflow the rollouts' discounted reward.
TEST(PackServeCheck, ASensorRangeAbove10kmIsRefused) {
  model::ModelParams p = pack::SmallTestParams();
  p.c_max_mm = 20000000;
  CheckRefused(p, "online", "bad_rollout_config");
}
