#include <CppUTest/TestHarness.h>

#include <cstring>

#include "mdptrack/tracker/version.hpp"

TEST_GROUP(Version){};

TEST(Version, MatchesProjectVersion) {
  STRCMP_EQUAL(MDPTRACK_PROJECT_VERSION, mdptrack::VersionString());
}
