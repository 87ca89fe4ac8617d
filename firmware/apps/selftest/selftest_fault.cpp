// Deliberately faulting firmware: executes an undefined instruction, which must end in the
// UsageFault handler (report on the console, exit status 3). Registered WILL_FAIL.
#include "mdptrack/platform/platform.hpp"

int main() {
  mdptrack::platform::WriteLine("selftest_fault: executing an undefined instruction");
  asm volatile(".inst.n 0xde00");  // UDF #0
  mdptrack::platform::WriteLine("selftest_fault: survived the undefined instruction");
  return 0;
}
