// Canary: host_tools must not include the firmware platform.
#include "mdptrack/platform/platform.hpp"
