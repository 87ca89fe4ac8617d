// A lib/ source that includes the firmware platform: tests/check_layers must refuse it.
#include "mdptrack/platform/platform.hpp"
