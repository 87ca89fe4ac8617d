// Canary: firmware must not include host_tools.
#include "sim/types.hpp"
