#include "io/input_file.hpp"

#include <filesystem>
#include <string>

#include "io/scratch.hpp"

// CppUTest last: its leak detector redefines operator new.
#include <CppUTest/TestHarness.h>

// Bounded reads: a file is read whole up to its format's cap and refused, with its name and the
// reason, beyond it, as a folder, or when it cannot be opened.

using namespace mdptrack;
using namespace mdptrack::io_test;

TEST_GROUP(InputFile){};

TEST(InputFile, AFileOfExactlyTheCapIsReadWholeAndOneByteMoreIsRefused) {
  ScratchFolder dir;
  const std::filesystem::path p = dir.path() / "t.bin";
  WriteAll(p, std::string(100, 'a'));
  std::string error;
  const auto bytes = io::ReadFileBounded(p, 100, "table", &error);
  CHECK(bytes.has_value());
  LONGS_EQUAL(100, bytes->size());
  CHECK_EQUAL('a', static_cast<char>((*bytes)[99]));
  CHECK_FALSE(io::ReadFileBounded(p, 99, "table", &error).has_value());
  CHECK(error.find("t.bin is larger than 99 bytes") != std::string::npos);
  CHECK(error.find("table") != std::string::npos);
}

TEST(InputFile, AFileLargerThanOneChunkKeepsEveryByte) {
  ScratchFolder dir;
  const std::filesystem::path p = dir.path() / "big.txt";
  std::string text;
  for (int i = 0; i < 200000; ++i) text.push_back(static_cast<char>('a' + i % 26));
  WriteAll(p, text);
  std::string error;
  const auto read = io::ReadTextFileBounded(p, text.size(), "track", &error);
  CHECK(read.has_value());
  CHECK(*read == text);
}

TEST(InputFile, AnEmptyFileIsEmptyNotAnError) {
  ScratchFolder dir;
  WriteAll(dir.path() / "e", "");
  std::string error;
  const auto read = io::ReadFileBounded(dir.path() / "e", 10, "table", &error);
  CHECK(read.has_value());
  CHECK(read->empty());
}

TEST(InputFile, AFolderAMissingFileAndAnEndlessDeviceAreRefusedByName) {
  ScratchFolder dir;
  std::string error;
  CHECK_FALSE(io::ReadFileBounded(dir.path(), 10, "config", &error).has_value());
  CHECK(error.find("is a folder") != std::string::npos);
  CHECK(error.find(dir.path().string()) != std::string::npos);

  CHECK_FALSE(io::ReadTextFileBounded(dir.path() / "none.json", 10, "config", &error));
  CHECK(error.find("cannot open config") != std::string::npos);
  CHECK(error.find("none.json") != std::string::npos);

  // /dev/zero never ends: at most cap + 1 bytes are read, then it is refused.
  CHECK_FALSE(io::ReadFileBounded("/dev/zero", 4096, "table", &error).has_value());
  CHECK(error.find("larger than 4096 bytes") != std::string::npos);
}
