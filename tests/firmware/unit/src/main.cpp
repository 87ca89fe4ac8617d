// main() of every firmware unit-test image: runs all registered tests; the exit status
// (SYS_EXIT_EXTENDED, QEMU's exit status) is 0 iff every test passed.
#include <CppUTest/TestHarness.h>

#include <cstdio>

int main() {
  // Unbuffered: the tests' printf lines and the runner's console lines keep their order.
  (void)std::setvbuf(stdout, nullptr, _IONBF, 0);
  return mdptrack::fwunit::RunAllTests() == 0 ? 0 : 1;
}
