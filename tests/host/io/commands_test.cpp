#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "io/process.hpp"
#include "io/scratch.hpp"
#include "pack/synthetic_policy.hpp"
#include "sim/output.hpp"
#include "solve/policy_file.hpp"

// CppUTest last: its leak detector redefines operator new.
#include <CppUTest/TestHarness.h>

// The real `mdptrack` binary on hostile names and clashing or unwritable outputs. Exit codes:
// 2 for a refused command line (checked before any work), 1 for a failed write.

using namespace mdptrack;
using namespace mdptrack::io_test;  // the scratch-folder helpers of io/scratch.hpp
namespace fs = std::filesystem;

namespace {

int Mdptrack(std::vector<std::string> args, const fs::path& cwd) {
  args.insert(args.begin(), MDPTRACK_CLI_PATH);
  return io::RunProgram(args, cwd, true);
}

/// A target driving east at 3 m/s for 60 s, as a csv: scenario.
void WriteTrack(const fs::path& p) {
  std::string text = "t,x,y\n";
  for (int i = 0; i <= 60; ++i) text += std::to_string(i) + "," + std::to_string(3 * i) + ",0\n";
  WriteAll(p, text);
}

bool HaveGnuplot() { return io::FindProgram("gnuplot").has_value(); }

}  // namespace

TEST_GROUP(GnuplotNames){};

TEST(GnuplotNames, QuotesAreDoubledAndLinesCannotBreak) {
  STRCMP_EQUAL("'cycloid'", sim::GnuplotQuoted("cycloid").c_str());
  STRCMP_EQUAL("'it''s'", sim::GnuplotQuoted("it's").c_str());
  STRCMP_EQUAL("'a b; system(\"x\")'", sim::GnuplotQuoted("a\nb; system(\"x\")").c_str());
}

TEST_GROUP(SimCommand){};

TEST(SimCommand, AnOutFolderWithShellCharactersIsJustAFolder) {
  ScratchFolder dir;
  const std::string out = "o'; touch PWNED; echo $(touch PWNED2) `touch PWNED3` x";
  LONGS_EQUAL(0, Mdptrack({"sim", "--scenario", "cycloid", "--controller", "heuristic", "--seeds",
                           "1", "--steps", "40", "--out", out},
                          dir.path()));
  LONGS_EQUAL(1, CountEntries(dir.path()));  // only the output folder, no stray file
  const fs::path folder = dir.path() / out;
  CHECK_TRUE(fs::is_regular_file(folder / "table2.csv"));
  CHECK_TRUE(fs::is_regular_file(folder / "track_cycloid_heuristic.csv"));
  CHECK_TRUE(fs::is_regular_file(folder / "distance_cycloid.gp"));
  if (HaveGnuplot()) CHECK_TRUE(fs::is_regular_file(folder / "distance_cycloid.png"));
}

TEST(SimCommand, ACsvNameWithAQuoteIsQuotedInTheScript) {
  ScratchFolder dir;
  const std::string track = "it's $(touch PWNED).csv";
  WriteTrack(dir.path() / track);
  LONGS_EQUAL(0, Mdptrack({"sim", "--scenario", "csv:" + track, "--controller", "heuristic",
                           "--seeds", "1", "--out", "out"},
                          dir.path()));
  LONGS_EQUAL(2, CountEntries(dir.path()));  // the track and the output folder
  const std::string base = "distance_csv_it's $(touch PWNED).csv";
  const std::string gp = ReadAll(dir.path() / "out" / (base + ".gp"));
  CHECK_TRUE(gp.find("set title 'csv:it''s $(touch PWNED).csv'\n") != std::string::npos);
  CHECK_TRUE(gp.find("plot 'track_csv_it''s $(touch PWNED).csv_heuristic.csv' using 1:9") !=
             std::string::npos);
  if (HaveGnuplot()) CHECK_TRUE(fs::is_regular_file(dir.path() / "out" / (base + ".png")));
}

TEST(SimCommand, AnOutFolderThatCannotBeMadeFailsBeforeTheBatch) {
  ScratchFolder dir;
  WriteAll(dir.path() / "file", "x");
  LONGS_EQUAL(2, Mdptrack({"sim", "--scenario", "cycloid", "--controller", "heuristic", "--seeds",
                           "1", "--steps", "10", "--out", "file/sub"},
                          dir.path()));
}

TEST_GROUP(SolveCommand){};

TEST(SolveCommand, AnOutputOntoItsOwnConfigIsRefusedAndTheConfigKept) {
  ScratchFolder dir;
  fs::copy(MDPTRACK_CONFIGS_DIR, dir.path() / "configs", fs::copy_options::recursive);
  const std::string before = ReadAll(dir.path() / "configs" / "table1.json");
  LONGS_EQUAL(2, Mdptrack({"solve", "--config", "configs/table1.json", "--out",
                           "./configs/../configs/table1.json"},
                          dir.path()));
  STRCMP_EQUAL(before.c_str(), ReadAll(dir.path() / "configs" / "table1.json").c_str());
}

TEST(SolveCommand, AMissingOutputFolderIsRefusedBeforeTheSolve) {
  ScratchFolder dir;
  LONGS_EQUAL(2, Mdptrack({"solve", "--config", std::string(MDPTRACK_CONFIGS_DIR) + "/table1.json",
                           "--out", "/nonexistent/x.policy"},
                          dir.path()));
  LONGS_EQUAL(0, CountEntries(dir.path()));
}

// --model-hash prints the config's hash and solves nothing (no --out needed, nothing written);
// a config the loader refuses is exit 2, and without --model-hash --out is still required.
TEST(SolveCommand, ModelHashPrintsTheHashAndSolvesNothing) {
  ScratchFolder dir;
  const std::string config = std::string(MDPTRACK_CONFIGS_DIR) + "/table1.json";
  LONGS_EQUAL(0, Mdptrack({"solve", "--config", config, "--model-hash"}, dir.path()));
  LONGS_EQUAL(0, CountEntries(dir.path()));
  LONGS_EQUAL(2, Mdptrack({"solve", "--config", config}, dir.path()));
  WriteAll(dir.path() / "bad.json", "{\"name\": 1}");
  LONGS_EQUAL(2, Mdptrack({"solve", "--config", "bad.json", "--model-hash"}, dir.path()));
}

TEST_GROUP(PackCommand){};

// --out-c names the accessors after the file's stem: a stem that is no C name is refused
// before any work, and nothing is written.
TEST(PackCommand, AnOutCStemThatIsNoCNameIsRefused) {
  ScratchFolder dir;
  WriteAll(dir.path() / "v.policy", "the policy bytes");
  for (const char* out : {"Fast-UAV.c", "1table.c", "my table.c"}) {
    LONGS_EQUAL(2, Mdptrack({"pack", "--policy", "v.policy", "--out-c", out}, dir.path()));
    LONGS_EQUAL(1, CountEntries(dir.path()));
  }
  LONGS_EQUAL(2, Mdptrack({"pack", "--policy", "v.policy", "--out-c", "t.c", "--out-bin", "t.h"},
                          dir.path()));
  LONGS_EQUAL(1, CountEntries(dir.path()));
}

TEST(PackCommand, OutputsOntoInputsOrEachOtherAreRefused) {
  ScratchFolder dir;
  WriteAll(dir.path() / "v.policy", "the policy bytes");
  const std::vector<std::vector<std::string>> clashes = {
      {"--out-bin", "v.policy"},
      {"--out-bin", "./v.policy"},
      {"--out-bin", "x", "--out-cpp", "./x"},
      {"--out-cpp", "same.hpp"},  // its header would be written over it
      {"--out-bin", "t.hpp", "--out-cpp", "t.cpp"},
      {"--out-cpp", "v.policy"},
  };
  for (const auto& outs : clashes) {
    std::vector<std::string> args = {"pack", "--policy", "v.policy"};
    args.insert(args.end(), outs.begin(), outs.end());
    LONGS_EQUAL(2, Mdptrack(args, dir.path()));
    STRCMP_EQUAL("the policy bytes", ReadAll(dir.path() / "v.policy").c_str());
    LONGS_EQUAL(1, CountEntries(dir.path()));
  }
  LONGS_EQUAL(
      2, Mdptrack({"pack", "--policy", "v.policy", "--out-bin", "/nonexistent/t.bin"}, dir.path()));
}

// A policy that solve can produce but the online controller cannot fly (48 headings: not a
// divisor of the 256-step angle circle) is refused with the reason, exit 2, nothing written.
TEST(PackCommand, AnAirframeTheOnlineControllerCannotFlyIsRefused) {
  ScratchFolder dir;
  model::ModelParams p = pack::SmallTestParams();
  p.heading_count = 48;
  const solve::PolicySet set = pack::SyntheticPolicySet(p, 1U);
  std::string error;
  CHECK_TRUE_TEXT(solve::WritePolicyFile(dir.path() / "h48.policy", set, &error), error.c_str());
  LONGS_EQUAL(
      2, Mdptrack({"pack", "--policy", "h48.policy", "--out-bin", "t.bin", "--out-cpp", "t.cpp"},
                  dir.path()));
  LONGS_EQUAL(1, CountEntries(dir.path()));  // only the policy
}

TEST_GROUP(BoundedInputs){};

namespace {

/// `mdptrack args...` with its standard input opened from `stdin_path` (a folder here), the
/// way a shell's `< path` would; its exit status, or -1.
int MdptrackWithStdin(const std::vector<std::string>& args, const char* stdin_path) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int in = ::open(stdin_path, O_RDONLY);
    const int null = ::open("/dev/null", O_WRONLY);
    if (in < 0 || null < 0 || ::dup2(in, 0) < 0 || ::dup2(null, 1) < 0 || ::dup2(null, 2) < 0) {
      ::_exit(127);
    }
    std::vector<char*> argv;
    std::string cli = MDPTRACK_CLI_PATH;
    argv.push_back(cli.data());
    std::vector<std::string> copy = args;
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  int status = 0;
  if (pid < 0 || ::waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

}  // namespace

TEST(BoundedInputs, FoldersAndEndlessDevicesAsInputsExitTwoNotAbort) {
  ScratchFolder dir;
  // Each would abort (an uncaught exception, or reading until bad_alloc) if read unbounded.
  const std::vector<std::vector<std::string>> refused = {
      {"guide", "--tables", "/tmp"},
      {"guide", "--tables", "/dev/zero"},
      {"solve", "--config", "/dev/zero", "--out", "x.policy"},
      {"sim", "--scenario", "csv:/dev/zero", "--controller", "rafi", "--seeds", "1"},
      {"sim", "--scenario", "csv:/tmp", "--controller", "rafi", "--seeds", "1"},
      {"pack", "--policy", "/dev/zero", "--out-bin", "t.bin"},
      {"pack", "--policy", "/tmp", "--out-bin", "t.bin"},
  };
  for (const auto& args : refused) {
    LONGS_EQUAL(2, Mdptrack(args, dir.path()));
  }
  LONGS_EQUAL(0, CountEntries(dir.path()));
}

TEST(BoundedInputs, GuideWithAFolderAsStandardInputExitsOne) {
  LONGS_EQUAL(1, MdptrackWithStdin({"guide", "--controller", "rafi"}, "/"));
}

TEST(SolveCommand, AModelAboveTheMemoryLimitIsRefusedBeforeAnythingIsAllocated) {
  ScratchFolder dir;
  const std::string config = std::string(MDPTRACK_CONFIGS_DIR) + "/table1.json";
  // Table I needs about 0.12 GiB by the estimate (13 speeds of 222 784 states): 10 MiB is
  // refused at once, before the solve, and nothing is written.
  LONGS_EQUAL(2, Mdptrack({"solve", "--config", config, "--out", "t.policy", "--max-memory", "10M"},
                          dir.path()));
  LONGS_EQUAL(0, CountEntries(dir.path()));
  LONGS_EQUAL(2,
              Mdptrack({"solve", "--config", config, "--out", "t.policy", "--max-memory", "lots"},
                       dir.path()));
}

TEST(SolveCommand, AModelOfBillionsOfStatesIsRefusedWithTheDefaultLimit) {
  ScratchFolder dir;
  // 1023 x 1023 vertices, 256 headings, 32 speeds: 8.6e9 states, far above any machine.
  const std::string configs = MDPTRACK_CONFIGS_DIR;
  std::string speeds;
  for (int s = 0; s < 32; ++s) speeds += (s == 0 ? "" : ",") + std::to_string(s);
  WriteAll(dir.path() / "huge.json",
           "{\"name\":\"huge\",\"description\":\"8.6e9 states\",\"airframe\":\"" + configs +
               "/airframes/table1_uav.json\",\"sensor\":\"" + configs +
               "/sensors/table1_camera.json\",\"grid\":{\"name\":\"g\",\"description\":\"d\","
               "\"extent_m\":12264.0,\"cell_m\":12.0},\"mdp\":{\"step_s\":1.0,"
               "\"heading_count\":256,\"action_count\":5,\"discount\":0.95,"
               "\"heading_keep_p\":0.8,\"distance_epsilon_m\":0.0001,\"target_speeds_m_s\":[" +
               speeds + "]}}");
  LONGS_EQUAL(2, Mdptrack({"solve", "--config", "huge.json", "--out", "h.policy"}, dir.path()));
  LONGS_EQUAL(1, CountEntries(dir.path()));  // only the config
}

TEST_GROUP(CommandLine){};

TEST(CommandLine, ARefusedCommandLineExitsTwo) {
  ScratchFolder dir;
  LONGS_EQUAL(2, Mdptrack({"solve", "--bogus"}, dir.path()));
  LONGS_EQUAL(2, Mdptrack({"solve", "--out", "x", "--threads", "99"}, dir.path()));
  LONGS_EQUAL(2, Mdptrack({}, dir.path()));
  LONGS_EQUAL(2, Mdptrack({"guide", "--controller", "nonesuch"}, dir.path()));
  LONGS_EQUAL(0, Mdptrack({"--help"}, dir.path()));
}

TEST_GROUP(GuideOptions){};

// Every option is used or refused: --policy with a controller that never reads it, and a
// --tables file that cannot be read, exit 2 instead of running with the option ignored.
TEST(GuideOptions, AnOptionNoControllerUsesIsRefused) {
  ScratchFolder dir;
  LONGS_EQUAL(2, Mdptrack({"guide", "--controller", "online", "--policy", "x.policy"}, dir.path()));
  LONGS_EQUAL(2, Mdptrack({"guide", "--controller", "rafi", "--policy", "x.policy"}, dir.path()));
  LONGS_EQUAL(2,
              Mdptrack({"guide", "--controller", "rafi", "--tables", "/nonexistent"}, dir.path()));
  LONGS_EQUAL(2, Mdptrack({"guide", "--tables", "/nonexistent"}, dir.path()));
  // What is used still runs (stdin is /dev/null: no lines, exit 0).
  LONGS_EQUAL(0, Mdptrack({"guide", "--controller", "npfg"}, dir.path()));
  LONGS_EQUAL(0, Mdptrack({"guide", "--controller", "lookup", "--reference"}, dir.path()));
}
