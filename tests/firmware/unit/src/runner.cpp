// The firmware unit-test runner: test registry, check primitives and RunAllTests for the
// CppUTest-compatible shim (include/CppUTest/TestHarness.h). Output goes to the semihosting
// console of firmware/platform.
#include <CppUTest/TestHarness.h>

#include <cstdio>
#include <cstring>

#include "mdptrack/platform/platform.hpp"

namespace mdptrack::fwunit {
namespace {

namespace platform = mdptrack::platform;

struct Registry {
  TestEntry* first = nullptr;
  TestEntry* last = nullptr;
  std::int32_t count = 0;
};

// Constant-initialised (no constructor runs), so registration from any static initialiser,
// in any order, sees a valid empty list.
constinit Registry g_registry;

struct RunState {
  std::int64_t checks = 0;
  bool current_failed = false;
};
constinit RunState g_run;

// Starts a failure line: "<file>:<line>: FAILED <macro>(<text>)".
void BeginFailure(const char* macro, const char* text, const char* file, int line) {
  std::fflush(stdout);  // the test's own printf output first
  g_run.current_failed = true;
  platform::Write(file);
  platform::Write(":");
  platform::WriteInt(line);
  platform::Write(": FAILED ");
  platform::Write(macro);
  platform::Write("(");
  platform::Write(text);
  platform::Write(")");
}

void WriteDouble(double value) {
  char text[40];
  (void)std::snprintf(text, sizeof(text), "%.9g", value);
  platform::Write(text);
}

}  // namespace

int Register(TestEntry* entry) {
  entry->next = nullptr;
  if (g_registry.last == nullptr) {
    g_registry.first = entry;
  } else {
    g_registry.last->next = entry;
  }
  g_registry.last = entry;
  ++g_registry.count;
  return 0;
}

bool CheckBool(bool ok, const char* macro, const char* text, const char* message, const char* file,
               int line) {
  ++g_run.checks;
  if (ok) return true;
  BeginFailure(macro, text, file, line);
  if (message != nullptr) {
    platform::Write(" \"");
    platform::Write(message);
    platform::Write("\"");
  }
  platform::Write("\n");
  return false;
}

bool CheckSigned(bool ok, const char* macro, const char* text, std::int64_t expected,
                 std::int64_t actual, const char* file, int line) {
  ++g_run.checks;
  if (ok) return true;
  BeginFailure(macro, text, file, line);
  platform::Write(" expected ");
  platform::WriteInt(expected);
  platform::Write(" but was ");
  platform::WriteInt(actual);
  platform::Write("\n");
  return false;
}

bool CheckUnsigned(bool ok, const char* macro, const char* text, std::uint64_t expected,
                   std::uint64_t actual, const char* file, int line) {
  ++g_run.checks;
  if (ok) return true;
  BeginFailure(macro, text, file, line);
  platform::Write(" expected ");
  platform::WriteUint(expected);
  platform::Write(" but was ");
  platform::WriteUint(actual);
  platform::Write("\n");
  return false;
}

bool CheckDouble(const char* text, double expected, double actual, double tolerance,
                 const char* file, int line) {
  ++g_run.checks;
  const double diff = expected > actual ? expected - actual : actual - expected;
  // NaN anywhere fails (the comparison is false), as in CppUTest.
  if (diff <= tolerance) return true;
  BeginFailure("DOUBLES_EQUAL", text, file, line);
  platform::Write(" expected ");
  WriteDouble(expected);
  platform::Write(" but was ");
  WriteDouble(actual);
  platform::Write(" threshold ");
  WriteDouble(tolerance);
  platform::Write("\n");
  return false;
}

bool CheckString(const char* text, const char* expected, const char* actual, const char* file,
                 int line) {
  ++g_run.checks;
  const bool ok = (expected == nullptr || actual == nullptr) ? expected == actual
                                                             : std::strcmp(expected, actual) == 0;
  if (ok) return true;
  BeginFailure("STRCMP_EQUAL", text, file, line);
  platform::Write(" expected \"");
  platform::Write(expected == nullptr ? "(null)" : expected);
  platform::Write("\" but was \"");
  platform::Write(actual == nullptr ? "(null)" : actual);
  platform::Write("\"\n");
  return false;
}

bool CheckMemory(const char* text, const void* expected, const void* actual, std::size_t size,
                 const char* file, int line) {
  ++g_run.checks;
  const auto* e = static_cast<const unsigned char*>(expected);
  const auto* a = static_cast<const unsigned char*>(actual);
  std::size_t at = 0;  // first differing byte
  if (size != 0U && (e == nullptr || a == nullptr)) {
    at = 0;
  } else {
    while (at < size && e[at] == a[at]) ++at;
    if (at == size) return true;
  }
  BeginFailure("MEMCMP_EQUAL", text, file, line);
  platform::Write(" first difference at byte ");
  platform::WriteUint(at);
  platform::Write(" of ");
  platform::WriteUint(size);
  platform::Write("\n");
  return false;
}

int RunAllTests() {
  std::int32_t failures = 0;
  std::int32_t run = 0;
  // Bounded by the registry size: every entry is visited once.
  for (TestEntry* e = g_registry.first; e != nullptr && run < g_registry.count; e = e->next) {
    platform::Write("TEST(");
    platform::Write(e->group);
    platform::Write(", ");
    platform::Write(e->name);
    platform::Write(")\n");
    g_run.current_failed = false;
    Test* test = e->create();
    test->setup();
    if (!g_run.current_failed) test->testBody();
    test->teardown();
    delete test;
    std::fflush(stdout);
    if (g_run.current_failed) {
      ++failures;
      platform::Write("  failed: ");
      platform::Write(e->file);
      platform::Write(":");
      platform::WriteInt(e->line);
      platform::Write("\n");
    }
    ++run;
  }
  platform::Write("unit: ");
  platform::WriteInt(run);
  platform::Write(" tests, ");
  platform::WriteInt(failures);
  platform::Write(" failures, ");
  platform::WriteInt(g_run.checks);
  platform::Write(" checks\n");
  if (run == 0) {
    platform::WriteLine("unit: no tests registered");
    return 1;
  }
  return failures;
}

}  // namespace mdptrack::fwunit
