#include "utm_stream.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>

#include "guide_protocol.hpp"
#include "mdptrack/model/model_params.hpp"
#include "protocol_tracker_controller.hpp"
#include "sim/runner.hpp"
#include "sim/scenario.hpp"

// CppUTest last: its operator new macros must not reach the standard headers.
#include <CppUTest/TestHarness.h>

extern char** environ;

namespace mdptrack::e2e {

namespace fw = guide_fw;

namespace {

std::string MmText(int64_t mm) {
  const int64_t magnitude = mm < 0 ? -mm : mm;
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%s%lld.%03lld", mm < 0 ? "-" : "",
                static_cast<long long>(magnitude / 1000), static_cast<long long>(magnitude % 1000));
  return buf;
}

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

std::string ShiftedLine(const std::string& line, int64_t shift_mm) {
  const fw::ParsedLine p = fw::ParseLine(line.data(), line.size());
  CHECK(p.error == fw::LineError::kNone);
  std::vector<std::string> f = Split(line);
  CHECK(f.size() >= 6);
  if (p.has_obs) {
    f[1] = MmText(p.obs_x_mm + shift_mm);
    f[2] = MmText(p.obs_y_mm + shift_mm);
  }
  f[3] = MmText(p.uav_x_mm + shift_mm);
  f[4] = MmText(p.uav_y_mm + shift_mm);
  std::string out = f[0];
  for (size_t i = 1; i < f.size(); ++i) out += "," + f[i];
  return out;
}

std::vector<std::string> NearOriginStream() {
  const sim::CsvTrackResult made = sim::MakeScenario("cycloid");
  CHECK_TRUE_TEXT(made.scenario.has_value(), made.error.c_str());
  sim::ObservationModel noise;
  noise.dropout_probability = 0.05;  // Dropout lines too (empty observation fields).
  const std::vector<std::optional<sim::Vec2>> obs = sim::Observe(made.scenario->track, noise, 2);
  sim::ControllerSetup setup;
  setup.airframe = sim::AirframeFromModel(mdptrack::model::TableWindParams());
  mdptrack::e2e::ProtocolTrackerController host(mdptrack::tracker::ControllerMode::kOnline);
  static_cast<void>(sim::RunClosedLoop(*made.scenario, obs, host, setup));
  STRCMP_EQUAL("", host.error().c_str());
  std::vector<std::string> lines;
  for (const std::string& l : host.lines()) lines.push_back(ShiftedLine(l, 0));
  return lines;
}

std::vector<std::string> RunOnLines(const std::vector<std::string>& argv,
                                    const std::vector<std::string>& lines, const std::string& tag,
                                    int* status) {
  const std::string dir = MDPTRACK_E2E_RECORD_DIR;
  const std::string in_path = dir + "/utm_" + tag + "_in.txt";
  const std::string out_path = dir + "/utm_" + tag + "_out.txt";
  {
    std::ofstream in(in_path);
    for (const std::string& l : lines) in << l << '\n';
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, in_path.c_str(), O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  LONGS_EQUAL(0, rc);
  int wstatus = 0;
  CHECK(waitpid(pid, &wstatus, 0) == pid);
  *status = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : -1;
  std::vector<std::string> out;
  std::ifstream reply(out_path);
  std::string l;
  while (std::getline(reply, l)) out.push_back(l);
  return out;
}

namespace {
size_t Turns(const std::vector<std::string>& replies) {
  size_t turns = 0;
  for (const std::string& r : replies) turns += r.substr(r.find(',') + 1) != "0.0";
  return turns;
}
}  // namespace

std::vector<std::string> CheckSameRepliesAt5e6(const std::vector<std::string>& argv,
                                               const std::string& tag) {
  const std::vector<std::string> base = NearOriginStream();
  std::vector<std::string> utm;
  for (const std::string& l : base) utm.push_back(ShiftedLine(l, kUtmShiftMm));
  CHECK(utm[0].find(",5000") != std::string::npos);  // The shift is there.
  int status_base = -1;
  int status_utm = -1;
  const std::vector<std::string> r_base = RunOnLines(argv, base, tag + "_base", &status_base);
  const std::vector<std::string> r_utm = RunOnLines(argv, utm, tag + "_5e6", &status_utm);
  LONGS_EQUAL(0, status_base);
  LONGS_EQUAL(0, status_utm);
  LONGS_EQUAL(base.size(), r_base.size());
  LONGS_EQUAL(base.size(), r_utm.size());
  for (size_t i = 0; i < r_base.size(); ++i) {
    CHECK_TRUE_TEXT(r_base[i].find("error") == std::string::npos, r_base[i].c_str());
    STRCMP_EQUAL(r_base[i].c_str(), r_utm[i].c_str());
  }
  CHECK(Turns(r_base) > 10);  // A stream that never turns would agree trivially.
  return r_utm;
}

}  // namespace mdptrack::e2e
