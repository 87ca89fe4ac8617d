#include <filesystem>
#include <string>
#include <vector>

#include "io/process.hpp"
#include "io/scratch.hpp"
#include "sim/output.hpp"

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
