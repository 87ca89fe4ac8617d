// Deliberately overflowing firmware: recursion 1e6 frames deep (~64 MB of stack, far beyond
// the 8 KiB reservation) runs the stack off the bottom of RAM. It must end in a fault or a
// QEMU lockup, never return normally. Registered WILL_FAIL.
#include <cstdint>

#include "mdptrack/platform/platform.hpp"

namespace {

// Read at run time so the compiler can neither bound nor remove the recursion.
volatile std::uint32_t recursion_limit = 1000000U;

// Each frame keeps 64 bytes live so the recursion cannot be turned into a loop.
__attribute__((noinline)) std::uint32_t Recurse(std::uint32_t depth) {
  volatile std::uint32_t frame[16];
  for (std::uint32_t i = 0; i < 16U; ++i) {
    frame[i] = depth + i;
  }
  if (depth >= recursion_limit) {
    return frame[0];
  }
  return Recurse(depth + 1U) + frame[depth % 16U];
}

}  // namespace

int main() {
  mdptrack::platform::WriteLine("selftest_stack_overflow: recursing 1e6 frames deep");
  const std::uint32_t result = Recurse(0U);
  mdptrack::platform::WriteLine("selftest_stack_overflow: recursion returned");
  return result == 0xFFFFFFFFU ? 1 : 0;
}
