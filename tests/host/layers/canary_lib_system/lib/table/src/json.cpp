// Canary: lib/ is freestanding; a host library header is refused.
#include <nlohmann/json.hpp>
