#include "mdptrack/tracker/version.hpp"

namespace mdptrack {

const char* VersionString() { return "0.1.0"; }

}  // namespace mdptrack
