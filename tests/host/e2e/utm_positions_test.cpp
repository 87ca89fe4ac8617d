// UTM-sized positions through the line protocol. A closed-loop stream near the world origin
// (the cycloid, online, through the firmware's parser and the host-built lib/ Tracker) is
// written with every position in whole mm, then again shifted by +5e6 m on both axes (exact
// decimal arithmetic on the text). Both streams must get the same reply bytes from the host
// `mdptrack guide` (group UtmPositions, in host.e2e) and from the guide firmware in QEMU
// (E2eQemu, in host.e2e_qemu and fw.e2e): the local origin makes the shift invisible.
#include <string>
#include <vector>

#include "utm_stream.hpp"

// CppUTest last: its operator new macros must not reach the standard headers.
#include <CppUTest/TestHarness.h>

using mdptrack::e2e::RunOnLines;

TEST_GROUP(UtmPositions){};

TEST(UtmPositions, TheHostGuideRepliesAt5e6mAsNearTheOrigin) {
  mdptrack::e2e::CheckSameRepliesAt5e6({MDPTRACK_CLI_PATH, "guide", "--controller", "online"},
                                       "host_online");
  mdptrack::e2e::CheckSameRepliesAt5e6({MDPTRACK_CLI_PATH, "guide", "--controller", "lookup"},
                                       "host_lookup");
}

TEST(UtmPositions, BeyondTheLibraryRangeOfTheOriginIsOutOfRange) {
  // Origin (5e6, -3e6) from the first line (uav 5000040, -3000020 m); a position 1e6 m from
  // it is in, a mm further is out, whatever field.
  const std::vector<std::string> lines = {
      "0,5000100,-3000000,5000040,-3000020,0",
      "1,6000000,-3000000,5000050,-3000020,0",
      "2,6000000.001,-3000000,5000060,-3000020,0",
      "2,5000100,-4000000.001,5000060,-3000020,0",
      "2,5000100,-3000000,3999999.999,-3000020,0",
      "2,5000100,-3000000,5000060,-1999999.999,0",
      "2,,,5000060,-1999999.999,0",
      "2,5000100,-3000000,5000060,-3000020,0",
  };
  const std::vector<std::string> expect_prefix = {
      "0,",
      "1,",
      "2,error,out_of_range:obs_x",
      "2,error,out_of_range:obs_y",
      "2,error,out_of_range:uav_x",
      "2,error,out_of_range:uav_y",
      "2,error,out_of_range:uav_y",
      "2,",
  };
  int status = -1;
  const std::vector<std::string> replies =
      RunOnLines({MDPTRACK_CLI_PATH, "guide"}, lines, "host_range", &status);
  LONGS_EQUAL(0, status);
  LONGS_EQUAL(expect_prefix.size(), replies.size());
  for (size_t i = 0; i < replies.size(); ++i) {
    CHECK_TRUE_TEXT(replies[i].rfind(expect_prefix[i], 0) == 0, replies[i].c_str());
    if (expect_prefix[i].find("error") == std::string::npos) {
      CHECK_TRUE_TEXT(replies[i].find("error") == std::string::npos, replies[i].c_str());
    }
  }
}
