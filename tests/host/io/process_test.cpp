#include "io/process.hpp"

#include <filesystem>
#include <string>

#include "io/scratch.hpp"

// CppUTest last: its leak detector redefines operator new.
#include <CppUTest/TestHarness.h>

using namespace mdptrack;
using io_test::ScratchFolder;
namespace fs = std::filesystem;

TEST_GROUP(Process){};

TEST(Process, ProgramsAreFoundOnPathWithoutAShell) {
  CHECK_TRUE(io::FindProgram("sh").has_value());
  CHECK_FALSE(io::FindProgram("mdptrack-no-such-program").has_value());
  CHECK_FALSE(io::FindProgram("").has_value());
}

TEST(Process, ArgumentsAreNeverInterpreted) {
  ScratchFolder dir;
  const std::string name = "a b'; touch PWNED; echo $(touch PWNED2) `touch PWNED3`";
  LONGS_EQUAL(0, io::RunProgram({"touch", name}, dir.path(), true));
  CHECK_TRUE(fs::exists(dir.path() / name));  // one file, named literally, in the folder
  CHECK_FALSE(fs::exists(dir.path() / "PWNED"));
  CHECK_FALSE(fs::exists(dir.path() / "PWNED2"));
  CHECK_FALSE(fs::exists(dir.path() / "PWNED3"));
  CHECK_FALSE(fs::exists("PWNED"));
}

TEST(Process, ExitStatusAndFailureToStart) {
  LONGS_EQUAL(0, io::RunProgram({"true"}, {}, true));
  LONGS_EQUAL(1, io::RunProgram({"false"}, {}, true));
  LONGS_EQUAL(127, io::RunProgram({"mdptrack-no-such-program"}, {}, true));
  LONGS_EQUAL(127, io::RunProgram({"true"}, "/nonexistent", true));
  LONGS_EQUAL(-1, io::RunProgram({}, {}, true));
}
