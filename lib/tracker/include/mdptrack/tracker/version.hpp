#pragma once

namespace mdptrack {

/// The library's version string, "major.minor.patch".
const char* VersionString();

}  // namespace mdptrack
