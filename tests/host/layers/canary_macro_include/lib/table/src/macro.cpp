// Canary: an include the gate cannot resolve is refused.
#define MDPTRACK_CANARY_HEADER "mdptrack/platform/platform.hpp"
#include MDPTRACK_CANARY_HEADER
