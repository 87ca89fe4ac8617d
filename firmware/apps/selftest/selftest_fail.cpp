// Deliberately failing firmware: exits with status 1. Its QEMU test is registered WILL_FAIL,
// proving that a firmware's failing exit status fails its CTest test.
#include "mdptrack/platform/platform.hpp"

int main() {
  mdptrack::platform::WriteLine("selftest_fail: exiting with status 1 on purpose");
  return 1;
}
