#include "mdptrack/tracker/version.hpp"

#include "mdptrack/mdptrack.h"

// The version string is spelled from mdptrack.h's macros, so the two cannot disagree
// (tests/host/tracker/version_test.cpp checks them against the CMake project version).
#define MDPTRACK_STRINGIFY_(x) #x
#define MDPTRACK_STRINGIFY(x) MDPTRACK_STRINGIFY_(x)

namespace mdptrack {

const char* VersionString() {
  return MDPTRACK_STRINGIFY(MDPTRACK_VERSION_MAJOR) "." MDPTRACK_STRINGIFY(
      MDPTRACK_VERSION_MINOR) "." MDPTRACK_STRINGIFY(MDPTRACK_VERSION_PATCH);
}

}  // namespace mdptrack
