// mdptrack's firmware unit-test shim: the subset of the CppUTest test macros that the portable
// lib/ unit tests use (the portable files of tests/host/<unit>/, listed in
// tests/firmware/unit/README.md), so the same test source runs under CppUTest on the host and
// as a firmware image in QEMU (tests/firmware/unit).
//
// Written for mdptrack (not derived from CppUTest). Differences from CppUTest:
// - No exceptions or longjmp: a failed check records the failure and `return`s from the
//   enclosing function. In a TEST body (a void function) that ends the test, as in CppUTest.
//   Inside a lambda or helper called by the test it ends only that call; the failure is still
//   counted and fails the test (checks there must be in void functions).
// - No memory-leak detection, no test filters, no plugins.
// - Values are printed as integers (LONGS/UNSIGNED_LONGS/BYTES/ENUMS/POINTERS), with 6
//   decimals (DOUBLES), or as strings (STRCMP).
//
// Supported: TEST_GROUP (with members, setup(), teardown()), TEST, CHECK, CHECK_TRUE,
// CHECK_FALSE, CHECK_TEXT, CHECK_EQUAL, LONGS_EQUAL, UNSIGNED_LONGS_EQUAL, BYTES_EQUAL,
// ENUMS_EQUAL_INT, POINTERS_EQUAL, DOUBLES_EQUAL, STRCMP_EQUAL, MEMCMP_EQUAL, FAIL.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace mdptrack::fwunit {

/// Base of every test: TEST_GROUP derives from it, TEST derives from the group.
class Test {
 public:
  Test() = default;
  Test(const Test&) = delete;
  Test& operator=(const Test&) = delete;
  virtual ~Test() = default;
  /// Runs before testBody (group fixture); a failed check here skips the body.
  virtual void setup() {}
  /// Runs after testBody, also when the body failed.
  virtual void teardown() {}
  /// The TEST body.
  virtual void testBody() = 0;
};

/// One registered test (a static object per TEST, linked into a list at static init).
struct TestEntry {
  const char* group;
  const char* name;
  const char* file;
  int line;
  Test* (*create)();
  TestEntry* next;
};

/// Appends `entry` to the registry (keeps source order within a file). Returns 0.
int Register(TestEntry* entry);

/// Runs every registered test; prints failures and the summary line
/// `unit: N tests, F failures, C checks`. Returns the number of failing tests.
[[nodiscard]] int RunAllTests();

// Check primitives: each counts one check and, when it fails, prints one line
// `<file>:<line>: FAILED <macro>(<text>) ...` and marks the current test failed.
// Each returns true iff the check passed.
bool CheckBool(bool ok, const char* macro, const char* text, const char* message, const char* file,
               int line);
bool CheckSigned(bool ok, const char* macro, const char* text, std::int64_t expected,
                 std::int64_t actual, const char* file, int line);
bool CheckUnsigned(bool ok, const char* macro, const char* text, std::uint64_t expected,
                   std::uint64_t actual, const char* file, int line);
bool CheckDouble(const char* text, double expected, double actual, double tolerance,
                 const char* file, int line);
bool CheckString(const char* text, const char* expected, const char* actual, const char* file,
                 int line);
bool CheckMemory(const char* text, const void* expected, const void* actual, std::size_t size,
                 const char* file, int line);

/// Wraps a value for CHECK_EQUAL: integers and enums print as integers, other types print
/// nothing (the expression text is still shown).
template <typename T>
std::int64_t PrintableValue(const T& v) {
  if constexpr (std::is_enum_v<T>) {
    return static_cast<std::int64_t>(static_cast<std::underlying_type_t<T>>(v));
  } else if constexpr (std::is_signed_v<T>) {
    return static_cast<std::int64_t>(v);
  } else {
    return static_cast<std::int64_t>(static_cast<std::uint64_t>(v));
  }
}

}  // namespace mdptrack::fwunit

#define MDPTRACK_FWUNIT_GROUP_CLASS(group) FwUnitGroup_##group
#define MDPTRACK_FWUNIT_TEST_CLASS(group, name) FwUnitTest_##group##_##name

#define TEST_GROUP(group) struct MDPTRACK_FWUNIT_GROUP_CLASS(group) : ::mdptrack::fwunit::Test

#define TEST(group, name)                                                                      \
  class MDPTRACK_FWUNIT_TEST_CLASS(group, name) final                                          \
      : public MDPTRACK_FWUNIT_GROUP_CLASS(group) {                                            \
   public:                                                                                     \
    void testBody() override;                                                                  \
    static ::mdptrack::fwunit::Test* Create() {                                                \
      return new MDPTRACK_FWUNIT_TEST_CLASS(group, name)();                                    \
    }                                                                                          \
  };                                                                                           \
  static ::mdptrack::fwunit::TestEntry                                                         \
      fwunit_entry_##group##_##name{                                                           \
          #group, #name, __FILE__, __LINE__, &MDPTRACK_FWUNIT_TEST_CLASS(group, name)::Create, \
          nullptr};                                                                            \
  [[maybe_unused]] static const int fwunit_registered_##group##_##name =                       \
      ::mdptrack::fwunit::Register(&fwunit_entry_##group##_##name);                            \
  void MDPTRACK_FWUNIT_TEST_CLASS(group, name)::testBody()

// `return` on failure: ends the enclosing void function (the TEST body).
#define MDPTRACK_FWUNIT_RETURN_IF(failed) \
  do {                                    \
    if (failed) return;                   \
  } while (false)

#define CHECK(condition)                                    \
  MDPTRACK_FWUNIT_RETURN_IF(!::mdptrack::fwunit::CheckBool( \
      static_cast<bool>(condition), "CHECK", #condition, nullptr, __FILE__, __LINE__))
#define CHECK_TRUE(condition)                               \
  MDPTRACK_FWUNIT_RETURN_IF(!::mdptrack::fwunit::CheckBool( \
      static_cast<bool>(condition), "CHECK_TRUE", #condition, nullptr, __FILE__, __LINE__))
#define CHECK_FALSE(condition)                              \
  MDPTRACK_FWUNIT_RETURN_IF(!::mdptrack::fwunit::CheckBool( \
      !static_cast<bool>(condition), "CHECK_FALSE", #condition, nullptr, __FILE__, __LINE__))
#define CHECK_TEXT(condition, text)                         \
  MDPTRACK_FWUNIT_RETURN_IF(!::mdptrack::fwunit::CheckBool( \
      static_cast<bool>(condition), "CHECK_TEXT", #condition, text, __FILE__, __LINE__))
#define FAIL(text)           \
  MDPTRACK_FWUNIT_RETURN_IF( \
      !::mdptrack::fwunit::CheckBool(false, "FAIL", "", text, __FILE__, __LINE__))

#define CHECK_EQUAL(expected, actual)                                                           \
  MDPTRACK_FWUNIT_RETURN_IF(!::mdptrack::fwunit::CheckSigned(                                   \
      (expected) == (actual), "CHECK_EQUAL", #expected ", " #actual,                            \
      ::mdptrack::fwunit::PrintableValue(expected), ::mdptrack::fwunit::PrintableValue(actual), \
      __FILE__, __LINE__))

// LONGS_EQUAL compares as `long` in CppUTest; int64_t here (wider on 32-bit targets, so a
// value that fits a host `long` compares the same).
#define MDPTRACK_FWUNIT_SIGNED_EQUAL(macro, expected, actual)                                    \
  do {                                                                                           \
    const auto fwunit_e = static_cast<std::int64_t>(expected);                                   \
    const auto fwunit_a = static_cast<std::int64_t>(actual);                                     \
    MDPTRACK_FWUNIT_RETURN_IF(!::mdptrack::fwunit::CheckSigned(fwunit_e == fwunit_a, macro,      \
                                                               #expected ", " #actual, fwunit_e, \
                                                               fwunit_a, __FILE__, __LINE__));   \
  } while (false)
#define LONGS_EQUAL(expected, actual) MDPTRACK_FWUNIT_SIGNED_EQUAL("LONGS_EQUAL", expected, actual)
#define ENUMS_EQUAL_INT(expected, actual) \
  MDPTRACK_FWUNIT_SIGNED_EQUAL("ENUMS_EQUAL_INT", expected, actual)

#define MDPTRACK_FWUNIT_UNSIGNED_EQUAL(macro, type, expected, actual)                              \
  do {                                                                                             \
    const auto fwunit_e = static_cast<type>(expected);                                             \
    const auto fwunit_a = static_cast<type>(actual);                                               \
    MDPTRACK_FWUNIT_RETURN_IF(!::mdptrack::fwunit::CheckUnsigned(fwunit_e == fwunit_a, macro,      \
                                                                 #expected ", " #actual, fwunit_e, \
                                                                 fwunit_a, __FILE__, __LINE__));   \
  } while (false)
#define UNSIGNED_LONGS_EQUAL(expected, actual) \
  MDPTRACK_FWUNIT_UNSIGNED_EQUAL("UNSIGNED_LONGS_EQUAL", std::uint64_t, expected, actual)
#define BYTES_EQUAL(expected, actual) \
  MDPTRACK_FWUNIT_UNSIGNED_EQUAL("BYTES_EQUAL", std::uint8_t, expected, actual)
#define POINTERS_EQUAL(expected, actual)                                             \
  MDPTRACK_FWUNIT_UNSIGNED_EQUAL(                                                    \
      "POINTERS_EQUAL", std::uintptr_t,                                              \
      reinterpret_cast<std::uintptr_t>(static_cast<const volatile void*>(expected)), \
      reinterpret_cast<std::uintptr_t>(static_cast<const volatile void*>(actual)))

#define DOUBLES_EQUAL(expected, actual, tolerance)                                        \
  MDPTRACK_FWUNIT_RETURN_IF(!::mdptrack::fwunit::CheckDouble(                             \
      #expected ", " #actual, static_cast<double>(expected), static_cast<double>(actual), \
      static_cast<double>(tolerance), __FILE__, __LINE__))
#define STRCMP_EQUAL(expected, actual)                                                         \
  MDPTRACK_FWUNIT_RETURN_IF(!::mdptrack::fwunit::CheckString(#expected ", " #actual, expected, \
                                                             actual, __FILE__, __LINE__))
#define MEMCMP_EQUAL(expected, actual, size)                                                   \
  MDPTRACK_FWUNIT_RETURN_IF(!::mdptrack::fwunit::CheckMemory(#expected ", " #actual, expected, \
                                                             actual, size, __FILE__, __LINE__))
