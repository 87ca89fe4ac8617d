#include <CppUTest/CommandLineTestRunner.h>
#include <CppUTest/MemoryLeakWarningPlugin.h>

// CppUTest's per-test leak detector reports process-lifetime caches (shared solved policies,
// function-local statics) as leaks. Leaks are checked by LeakSanitizer in the host-asan
// preset instead, over the whole process.
int main(int argc, char** argv) {
  MemoryLeakWarningPlugin::turnOffNewDeleteOverloads();
  return CommandLineTestRunner::RunAllTests(argc, argv);
}
