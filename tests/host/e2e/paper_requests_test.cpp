// The guide benchmark's input (tests/firmware/guide/paper_requests.txt) is fresh: it is the
// protocol lines of the online controller flown closed loop on the paper's cycloid,
// arrowhead and zigzag scenarios, exactly as host.e2e_qemu / fw.e2e send them (and record
// them in e2e_online_requests.txt). Closed loop, the lines depend on the Tracker's decisions,
// so a change of the online controller changes them; the host-built lib/ Tracker (bit-exact
// with the firmware, E2eQemu) regenerates them here without QEMU.
#include <cstdio>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "mdptrack/model/model_params.hpp"
#include "protocol_tracker_controller.hpp"
#include "sim/runner.hpp"
#include "sim/scenario.hpp"

// CppUTest last: its operator new macros must not reach the standard headers.
#include <CppUTest/TestHarness.h>

namespace sim = mdptrack::sim;

TEST_GROUP(GuideBenchInput){};

TEST(GuideBenchInput, PaperRequestsAreTheOnlineClosedLoopLines) {
  const std::string path =
      std::string(MDPTRACK_SOURCE_DIR) + "/tests/firmware/guide/paper_requests.txt";
  std::ifstream in(path);
  CHECK_TRUE_TEXT(in.is_open(), path.c_str());
  std::vector<std::string> committed;
  for (std::string line; std::getline(in, line);) committed.push_back(line);

  // The same setup as RunPaperScenarios (e2e_qemu_test.cpp).
  sim::ControllerSetup setup;
  setup.airframe = sim::AirframeFromModel(mdptrack::model::TableWindParams());
  setup.noise_variance_m2 = 5.0;
  std::vector<std::string> made;
  for (const char* name : {"cycloid", "arrowhead", "zigzag"}) {
    const sim::CsvTrackResult scenario = sim::MakeScenario(name);
    CHECK_TRUE_TEXT(scenario.scenario.has_value(), scenario.error.c_str());
    const std::vector<std::optional<sim::Vec2>> obs =
        sim::Observe(scenario.scenario->track, sim::ObservationModel{}, 1);
    mdptrack::e2e::ProtocolTrackerController host(mdptrack::tracker::ControllerMode::kOnline);
    static_cast<void>(sim::RunClosedLoop(*scenario.scenario, obs, host, setup));
    STRCMP_EQUAL("", host.error().c_str());
    made.insert(made.end(), host.lines().begin(), host.lines().end());
  }
  // On failure: regenerate from the e2e record, `MDPTRACK_GUIDE_ELF=<f405>/bin/guide.elf
  // e2e_test -g E2eQemu -n OnlinePaperScenariosBitExactAndWithinOnePercent`, then copy
  // <host build>/tests/host/e2e/e2e_online_requests.txt to paper_requests.txt.
  LONGS_EQUAL(made.size(), committed.size());
  for (size_t i = 0; i < made.size(); ++i) {
    if (made[i] != committed[i]) {
      std::printf("paper_requests.txt line %zu: committed '%s', made '%s'\n", i + 1,
                  committed[i].c_str(), made[i].c_str());
    }
    STRCMP_EQUAL(made[i].c_str(), committed[i].c_str());
  }
}
