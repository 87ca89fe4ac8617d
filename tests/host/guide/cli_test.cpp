#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "config/default_paths.hpp"
#include "guide/protocol.hpp"
#include "guide/session.hpp"
#include "mdptrack/fixed/angle.hpp"
#include "sim/baselines.hpp"
#include "sim/policy.hpp"
#include "sim/registry.hpp"
#include "sim/scenario.hpp"

// CppUTest last: its leak detector redefines operator new.
#include <CppUTest/TestHarness.h>

// The real `mdptrack guide` binary as a subprocess: a file piped through it, from another
// working directory, every output line checked against the in-process session.

using namespace mdptrack;

namespace {

struct Piped {
  int status = -1;
  std::vector<std::string> lines;
};

Piped PipeThrough(const std::string& args, const std::filesystem::path& input) {
  Piped p;
  const std::string cmd =
      "cd / && '" MDPTRACK_CLI_PATH "' guide " + args + " < '" + input.string() + "' 2>/dev/null";
  FILE* f = popen(cmd.c_str(), "r");
  if (f == nullptr) return p;
  std::string cur;
  for (int c = std::fgetc(f); c != EOF; c = std::fgetc(f)) {
    if (c == '\n') {
      p.lines.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(static_cast<char>(c));
    }
  }
  if (!cur.empty()) p.lines.push_back(cur + "<no newline>");
  const int raw = pclose(f);
  p.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return p;
}

/// A noisy cycloid run as guide input, with dropouts and malformed lines mixed in.
std::string MakeInput() {
  const sim::Scenario sc = sim::CycloidScenario(60);
  const auto obs = sim::Observe(sc.track, {5.0, 0.1, 2}, 9);
  std::ostringstream os;
  os.precision(17);
  sim::UavState uav = sc.uav_start;
  for (size_t k = 0; k < sc.track.size(); ++k) {
    os << sc.track[k].t_s << ',';
    if (obs[k])
      os << obs[k]->x << ',' << obs[k]->y;
    else
      os << ',';
    os << ',' << uav.position_m.x << ',' << uav.position_m.y << ',' << uav.heading_rad << '\n';
    if (k % 17 == 5) os << "oops,1,2\n";
    if (k % 23 == 7) os << sc.track[k].t_s + 0.5 << ",nan,0,0,0,0\n";
    // The UAV flies straight in this file; the guide only answers.
    uav = sim::StepUav(uav, 0.0, sim::AirframeFromModel(model::TableWindParams()));
  }
  os << std::string(5000, ',') << "\n";
  return os.str();
}

}  // namespace

TEST_GROUP(GuideCli){};

TEST(GuideCli, EveryLineAnsweredLikeTheInProcessSession) {
  const auto path = std::filesystem::temp_directory_path() / "mdptrack_guide_cli_input.csv";
  const std::string input = MakeInput();
  std::ofstream(path) << input;
  for (const char* name : {"rafi", "heuristic", "lgvf", "l1"}) {
    const Piped got = PipeThrough(std::string("--controller ") + name, path);
    LONGS_EQUAL_TEXT(0, got.status, name);
    sim::ControllerSetup setup;
    setup.airframe = sim::AirframeFromModel(model::TableWindParams());
    guide::GuideSession session(sim::DefaultRegistry().Make(name, {}, nullptr), setup);
    std::istringstream in(input);
    std::ostringstream want_text;
    const size_t n = session.Run(in, want_text);
    std::istringstream want_lines(want_text.str());
    LONGS_EQUAL_TEXT(n, got.lines.size(), name);
    size_t errors = 0;
    for (const auto& line : got.lines) {
      std::string want;
      std::getline(want_lines, want);
      STRCMP_EQUAL_TEXT(want.c_str(), line.c_str(), name);
      if (line.find(",error,") != std::string::npos) ++errors;
    }
    // 4 "oops" lines, 3 NaN lines and the long line.
    LONGS_EQUAL_TEXT(4 + 3 + 1, errors, name);
  }
}

TEST(GuideCli, NoOptionsFromAnotherDirectory) {
  // Default controller and the committed Table I set, found from any working directory.
  CHECK_TRUE_TEXT(!sim::DefaultPolicyPath().empty(), "the committed Table I set is missing");
  const auto path = std::filesystem::temp_directory_path() / "mdptrack_guide_cli_default.csv";
  const std::string input = MakeInput();
  std::ofstream(path) << input;
  const Piped got = PipeThrough("", path);
  LONGS_EQUAL(0, got.status);
  size_t lines = 0;
  for (const char c : input) lines += c == '\n' ? 1U : 0U;
  LONGS_EQUAL(lines, got.lines.size());
  // The five actions as the Q16 heading changes the lib builds, in the reply's spelling.
  std::vector<std::string> actions;
  for (int32_t k = -2; k <= 2; ++k) {
    const std::string a =
        guide::FormatAnswer("", fixed::Angle::FromHeadingIndex(k, 64).ToRadQ16().raw());
    actions.push_back(a.substr(1));
  }
  size_t answered = 0;
  for (const auto& line : got.lines) {
    if (line.find(",error,") != std::string::npos) continue;
    const std::string change = line.substr(line.find(',') + 1);
    CHECK_TEXT(std::find(actions.begin(), actions.end(), change) != actions.end(), line.c_str());
    ++answered;
  }
  // MakeInput's 60 track steps are answered with a heading change; its 8 malformed lines
  // (4 "oops", 3 NaN, 1 overlong) with an error.
  LONGS_EQUAL(60, answered);
  LONGS_EQUAL(lines - 60, got.lines.size() - answered);
}

TEST(GuideCli, BadOptionsFailBeforeReading) {
  const auto path = std::filesystem::temp_directory_path() / "mdptrack_guide_cli_empty.csv";
  std::ofstream(path) << "";
  const Piped unknown = PipeThrough("--controller autopilot", path);
  CHECK(unknown.status != 0);
  CHECK(unknown.lines.empty());
  const Piped eof = PipeThrough("--controller rafi", path);
  LONGS_EQUAL(0, eof.status);  // EOF at once: clean exit
  CHECK(eof.lines.empty());
}

// --config is read: a sensor with a bad obs_sigma_m or a config of another model than the
// table is refused (exit 2, nothing answered); a stated sigma is used (the online replies to
// a noisy stream differ from those with the sigma learned from the default prior).
TEST(GuideCli, ConfigIsReadSensorSigmaUsedBadOnesRefused) {
  const auto dir = std::filesystem::temp_directory_path() / "mdptrack_guide_cli_config";
  std::filesystem::create_directories(dir);
  const std::filesystem::path configs = config::SourceDir() / "tables" / "configs";
  auto write_config = [&](const std::string& name, const std::string& sensor,
                          const std::string& airframe) {
    const auto p = dir / name;
    std::ofstream(p) << "{\"airframe\": " << airframe << ", \"sensor\": " << sensor
                     << ", \"grid\": \"" << (configs / "grids/table1_grid.json").string()
                     << "\", \"mdp\": {\"step_s\": 1.0, \"heading_count\": 64, \"action_count\": 5,"
                     << " \"discount\": 0.95, \"heading_keep_p\": 0.8, \"distance_epsilon_m\": "
                     << "0.0001, \"target_speeds_m_s\": [0,1,2,3,4,5,6,7,8,9,10,11,12,14,17,20]}}";
    return p;
  };
  const std::string table1_uav = "{\"speed_m_s\": 12.0, \"min_turn_radius_m\": 60.0}";
  const auto stated =
      write_config("stated.json", "{\"c_max_m\": 300.0, \"obs_sigma_m\": 20.0}", table1_uav);
  const auto bad =
      write_config("bad.json", "{\"c_max_m\": 300.0, \"obs_sigma_m\": -3}", table1_uav);
  const auto other = write_config("other.json", "{\"c_max_m\": 300.0}",
                                  "{\"speed_m_s\": 14.0, \"min_turn_radius_m\": 60.0}");
  // 80 steps of a 4 m/s target seen with 20 m noise, the UAV flying straight past it.
  const auto input = dir / "input.csv";
  {
    const sim::Scenario sc = sim::StraightScenario(4.0, 80);
    const auto obs = sim::Observe(sc.track, {400.0, 0.0, 1}, 3);
    std::ofstream os(input);
    os.precision(17);
    sim::UavState uav = sc.uav_start;
    for (size_t k = 0; k < sc.track.size(); ++k) {
      os << sc.track[k].t_s << ',' << obs[k]->x << ',' << obs[k]->y << ',' << uav.position_m.x
         << ',' << uav.position_m.y << ',' << uav.heading_rad << '\n';
      uav = sim::StepUav(uav, 0.0, sim::AirframeFromModel(model::TableWindParams()));
    }
  }
  const Piped refused = PipeThrough("--config '" + bad.string() + "'", input);
  LONGS_EQUAL(2, refused.status);
  CHECK(refused.lines.empty());
  const Piped mismatch = PipeThrough("--config '" + other.string() + "'", input);
  LONGS_EQUAL(2, mismatch.status);
  CHECK(mismatch.lines.empty());
  const Piped learned = PipeThrough("", input);
  const Piped told = PipeThrough("--config '" + stated.string() + "'", input);
  LONGS_EQUAL(0, learned.status);
  LONGS_EQUAL(0, told.status);
  LONGS_EQUAL(learned.lines.size(), told.lines.size());
  CHECK(learned.lines != told.lines);
  std::filesystem::remove_all(dir);
}
