// Self-test firmware: checks the platform layer under QEMU (run with -icount and stdin fed
// from tests/firmware/selftest_stdin.txt). Prints PASS/FAIL per check and exits with the
// number of failed checks (0 = all passed).
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "mdptrack/platform/platform.hpp"
#include "mdptrack/tracker/version.hpp"

namespace platform = mdptrack::platform;

extern "C" {
extern std::uint32_t mdptrack_stack_bottom[];
extern std::uint32_t mdptrack_stack_top[];
extern const std::uint8_t mdptrack_tables_start[];
extern const std::uint8_t mdptrack_tables_end[];
}

namespace {

// .data: must read back its initialiser, which only the startup copy puts in RAM.
volatile std::uint32_t data_word = 0xC0FFEE42U;
// .bss: must read as zero. QEMU starts with zeroed RAM, so this only catches a .bss that is
// not where the startup code zeroes it (e.g. a linker-symbol mix-up), not a missing memset.
constexpr std::size_t kBssWords = 8;
volatile std::uint32_t bss_words[kBssWords];
// A C++ static constructor must have run before main.
struct ConstructedFlag {
  ConstructedFlag() : value(0x5A5A5A5AU) {}
  volatile std::uint32_t value;
};
ConstructedFlag constructed_flag;

// A flash-resident table in the .tables output section.
__attribute__((section(".tables.selftest"), used)) const std::array<std::uint32_t, 4>
    kSelftestTable = {0x11111111U, 0x22222222U, 0x33333333U, 0x44444444U};

int failures = 0;

void Check(bool ok, const char* what) {
  platform::Write(ok ? "PASS " : "FAIL ");
  platform::WriteLine(what);
  if (!ok) {
    ++failures;
  }
}

bool StringEquals(const char* text, std::string_view expected) {
  return text != nullptr && std::string_view(text) == expected;
}

std::uintptr_t Address(const void* p) { return reinterpret_cast<std::uintptr_t>(p); }

void CheckMemory() {
  Check(data_word == 0xC0FFEE42U, ".data initialised from flash");
  bool bss_zero = true;
  for (std::size_t i = 0; i < kBssWords; ++i) {
    bss_zero = bss_zero && bss_words[i] == 0U;
  }
  Check(bss_zero, ".bss zeroed");
  Check(constructed_flag.value == 0x5A5A5A5AU, "C++ static constructor ran");

  const std::uintptr_t table = Address(kSelftestTable.data());
  Check(table >= Address(mdptrack_tables_start) && table < Address(mdptrack_tables_end) &&
            Address(mdptrack_tables_start) % 32U == 0U && kSelftestTable[3] == 0x44444444U,
        ".tables section holds the table, 32-byte aligned");

  std::uint32_t sp = 0;
  asm volatile("mov %0, sp" : "=r"(sp));
  Check(sp > Address(mdptrack_stack_bottom) && sp <= Address(mdptrack_stack_top),
        "stack pointer inside the reserved stack");
}

// Expects tests/firmware/selftest_stdin.txt: "hello mdptrack", a 100-byte line, "after long",
// then end of input.
void CheckReadLine() {
  std::array<char, 32> line{};
  platform::ReadLineResult r = platform::ReadLine(line.data(), line.size());
  Check(r.status == platform::ReadLineStatus::kOk && r.length_bytes == 14U &&
            StringEquals(line.data(), "hello mdptrack"),
        "ReadLine: first stdin line");

  r = platform::ReadLine(line.data(), line.size());
  Check(r.status == platform::ReadLineStatus::kTruncated && r.length_bytes == line.size() - 1U &&
            line[line.size() - 1U] == '\0' && line[0] == 'x',
        "ReadLine: over-long line truncated to capacity-1");

  r = platform::ReadLine(line.data(), line.size());
  Check(r.status == platform::ReadLineStatus::kOk && StringEquals(line.data(), "after long"),
        "ReadLine: rest of the over-long line dropped");

  r = platform::ReadLine(line.data(), line.size());
  Check(r.status == platform::ReadLineStatus::kEof && r.length_bytes == 0U && line[0] == '\0',
        "ReadLine: end of input");

  Check(platform::ReadLine(nullptr, 8U).status == platform::ReadLineStatus::kError &&
            platform::ReadLine(line.data(), 0U).status == platform::ReadLineStatus::kError,
        "ReadLine: nullptr / zero capacity rejected");
}

std::uint64_t MeasureLoop(std::uint32_t iterations) {
  platform::InsnCounterStart();
  platform::InsnCounterCalibrationLoop(iterations);
  return platform::InsnCounterElapsed();
}

// Differential check: run(n2) - run(n1) must be 4 * (n2 - n1) instructions.
void CheckCounter(const char* what, std::uint32_t iterations) {
  const std::uint64_t base = MeasureLoop(1U);
  const std::uint64_t measured = MeasureLoop(iterations + 1U) - base;
  const std::uint64_t expected =
      static_cast<std::uint64_t>(iterations) * platform::kCalibrationLoopInsnPerIteration;
  const std::uint64_t error = measured > expected ? measured - expected : expected - measured;
  // Tolerance: 1e-4 of the count. The SysTick wrap interrupt runs 5 instructions per 2^24
  // ticks (every ~780k instructions at 168 MHz, ~5.2M at 25 MHz): about 6.4e-6 of the count
  // at most, and tick quantisation is below one instruction. A wrong clock scale (e.g. the 21 MHz
  // reference clock instead of the 168 MHz CPU clock, or a different -icount shift) is off by a
  // factor of 2 or more.
  const std::uint64_t tolerance = expected / 10000U;
  platform::Write(what);
  platform::Write(": measured ");
  platform::WriteUint(measured);
  platform::Write(" insn, expected ");
  platform::WriteUint(expected);
  platform::Write(" +- ");
  platform::WriteUint(tolerance);
  platform::Write(", first-run overhead ");
  platform::WriteInt(static_cast<std::int64_t>(base) -
                     static_cast<std::int64_t>(platform::kCalibrationLoopInsnPerIteration));
  platform::Write("\n");
  Check(error <= tolerance, what);
}

}  // namespace

int main() {
  platform::WriteLine("selftest: console write works");
  // lib/ links into firmware: the library's version string is reachable and non-empty.
  const char* version = mdptrack::VersionString();
  platform::Write("selftest: mdptrack ");
  platform::WriteLine(version);
  Check(version != nullptr && version[0] != '\0', "lib/ (mdptrack) linked into the firmware");
  CheckMemory();
  CheckReadLine();
  platform::WriteKeyValue("insn_counter_ticks_per_insn_milli",
                          platform::InsnCounterTicksPerInsnMilli());
  CheckCounter("insn counter: 4M-instruction calibrated loop", 1000000U);
  CheckCounter("insn counter: 50M-instruction calibrated loop (SysTick wraps)", 12500000U);
  platform::WriteKeyValue("selftest_failures", failures);
  return failures;
}
