// Deliberately hanging firmware: never exits. Its test checks that the QEMU runner's timeout
// ends a firmware that does not exit, and fails it.
#include "mdptrack/platform/platform.hpp"

int main() {
  mdptrack::platform::WriteLine("selftest_hang: waiting forever on purpose");
  // Interrupts are never enabled here, so wfi sleeps for good (QEMU idles, no CPU burnt).
  while (true) {
    asm volatile("wfi");
  }
}
