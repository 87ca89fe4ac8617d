#include "io/output_file.hpp"

#include <filesystem>
#include <string>

#include "io/scratch.hpp"

// CppUTest last: its leak detector redefines operator new.
#include <CppUTest/TestHarness.h>

using namespace mdptrack;
using namespace mdptrack::io_test;  // the scratch-folder helpers of io/scratch.hpp
namespace fs = std::filesystem;

TEST_GROUP(OutputPaths){};

TEST(OutputPaths, SpellingsOfOneFileAreTheSamePath) {
  ScratchFolder dir;
  fs::create_directories(dir.path() / "sub");
  WriteAll(dir.path() / "a", "x");
  CHECK_TRUE(io::SamePath(dir.path() / "a", dir.path() / "." / "a"));
  CHECK_TRUE(io::SamePath(dir.path() / "a", dir.path() / "sub" / ".." / "a"));
  CHECK_TRUE(io::SamePath(dir.path() / "new", dir.path() / "sub" / ".." / "new"));  // not yet
  CHECK_FALSE(io::SamePath(dir.path() / "a", dir.path() / "sub" / "a"));
  fs::create_hard_link(dir.path() / "a", dir.path() / "link");
  CHECK_TRUE(io::SamePath(dir.path() / "a", dir.path() / "link"));
}

TEST(OutputPaths, AnOutputOnAnInputOrAnotherOutputIsRefusedInOneLine) {
  std::string error;
  CHECK_FALSE(
      io::CheckDistinctOutputs({{"--policy", "v.policy"}}, {{"--out-bin", "./v.policy"}}, &error));
  STRCMP_EQUAL("--out-bin ./v.policy is the same file as --policy v.policy", error.c_str());
  CHECK_FALSE(io::CheckDistinctOutputs({{"--policy", "v.policy"}},
                                       {{"--out-bin", "x"}, {"--out-cpp", "x"}}, &error));
  STRCMP_EQUAL("--out-cpp x is the same file as --out-bin x", error.c_str());
  CHECK_TRUE(io::CheckDistinctOutputs({{"--policy", "v.policy"}},
                                      {{"--out-bin", "t.bin"}, {"--out-cpp", "t.cpp"}}, &error));
}

TEST(OutputPaths, AMissingOrUnwritableFolderIsFoundBeforeWork) {
  ScratchFolder dir;
  std::string error;
  CHECK_FALSE(io::CheckWritableFile("/nonexistent/x", &error));
  CHECK_TRUE(error.find("/nonexistent") != std::string::npos);
  CHECK_FALSE(io::CheckWritableFile(dir.path(), &error));  // a folder, not a file
  CHECK_TRUE(io::CheckWritableFile(dir.path() / "out.policy", &error));
  CHECK_TRUE(io::PrepareOutputFolder(dir.path() / "a" / "b", &error));
  CHECK_TRUE(fs::is_directory(dir.path() / "a" / "b"));
  WriteAll(dir.path() / "file", "x");
  CHECK_FALSE(io::PrepareOutputFolder(dir.path() / "file", &error));
}

TEST_GROUP(AtomicWrite){};

TEST(AtomicWrite, ReplacesTheFileWhole) {
  ScratchFolder dir;
  const fs::path p = dir.path() / "out.txt";
  WriteAll(p, "old content that is longer");
  std::string error;
  CHECK_TRUE(io::WriteFileAtomically(p, std::string_view("new"), &error));
  STRCMP_EQUAL("new", ReadAll(p).c_str());
  LONGS_EQUAL(1, CountEntries(dir.path()));  // no temporary left
}

TEST(AtomicWrite, AFailedWriteLeavesTheOldFileAndNoTemporary) {
  ScratchFolder dir;
  const fs::path p = dir.path() / "out.txt";
  WriteAll(p, "the good file");
  std::string error;
  CHECK_FALSE(io::WriteFileAtomically(
      p,
      [](std::ostream& out) {
        out << "half of a";
        return false;  // the producer fails midway
      },
      &error));
  STRCMP_EQUAL("the good file", ReadAll(p).c_str());
  LONGS_EQUAL(1, CountEntries(dir.path()));
  CHECK_TRUE(error.find("out.txt") != std::string::npos);
}

TEST(AtomicWrite, AFolderInTheWayIsAnErrorAndNoTemporaryIsLeft) {
  ScratchFolder dir;
  fs::create_directories(dir.path() / "taken" / "inside");
  std::string error;
  CHECK_FALSE(io::WriteFileAtomically(dir.path() / "taken", std::string_view("x"), &error));
  CHECK_TRUE(fs::is_directory(dir.path() / "taken" / "inside"));
  LONGS_EQUAL(1, CountEntries(dir.path()));
  CHECK_FALSE(io::WriteFileAtomically("/nonexistent/x", std::string_view("x"), &error));
}

TEST(AtomicWrite, ANewFileGetsTheUsualPermissions) {
  ScratchFolder dir;
  const fs::path p = dir.path() / "new.txt";
  std::string error;
  CHECK_TRUE(io::WriteFileAtomically(p, std::string_view("x"), &error));
  const auto perms = fs::status(p).permissions();
  CHECK_TRUE((perms & fs::perms::owner_read) != fs::perms::none);
  CHECK_TRUE((perms & fs::perms::others_read) != fs::perms::none ||
             (perms & fs::perms::owner_write) != fs::perms::none);
}
