// Instruction counter on SysTick. Under `qemu-system-arm -icount shift=N` each instruction
// advances virtual time by 2^N ns, and SysTick (clocked from the CPU clock, CLKSOURCE = 1)
// counts that virtual time, so ticks convert exactly to instructions:
//   instructions = ticks * 1e9 / (systick_hz * 2^N)
// The 24-bit down-counter is extended by counting its wraps in the SysTick interrupt.
#include <cstdint>

#include "mdptrack/platform/platform.hpp"

#ifndef MDPTRACK_SYSTICK_HZ
#error "MDPTRACK_SYSTICK_HZ (SysTick clock in Hz) must be defined by the build"
#endif
#ifndef MDPTRACK_ICOUNT_SHIFT
#error "MDPTRACK_ICOUNT_SHIFT (qemu -icount shift) must be defined by the build"
#endif

namespace {

constexpr std::uint64_t kSysTickHz = MDPTRACK_SYSTICK_HZ;
constexpr std::uint32_t kIcountShift = MDPTRACK_ICOUNT_SHIFT;
constexpr std::uint64_t kNsPerSecond = 1000000000U;
static_assert(kIcountShift <= 10U, "shift beyond 10 would overflow the tick conversion");

// SysTick registers (ARMv7-M ARM, B3.3).
constexpr std::uintptr_t kSystCsr = 0xE000E010U;
constexpr std::uintptr_t kSystRvr = 0xE000E014U;
constexpr std::uintptr_t kSystCvr = 0xE000E018U;
constexpr std::uintptr_t kScbIcsr = 0xE000ED04U;
constexpr std::uint32_t kCsrEnable = 1U << 0;
constexpr std::uint32_t kCsrTickInt = 1U << 1;
constexpr std::uint32_t kCsrClkSourceCpu = 1U << 2;
constexpr std::uint32_t kIcsrPendStSet = 1U << 26;
constexpr std::uint32_t kReload = 0x00FFFFFFU;  // full 24-bit range
constexpr std::uint64_t kTicksPerWrap = static_cast<std::uint64_t>(kReload) + 1U;

volatile std::uint32_t& Reg(std::uintptr_t address) {
  return *reinterpret_cast<volatile std::uint32_t*>(address);
}

volatile std::uint32_t systick_wraps = 0;
std::uint64_t start_ticks = 0;

// Total ticks since the counter was enabled, consistent across a wrap: with interrupts
// masked, a wrap that happened but is not yet counted shows as a pending SysTick.
std::uint64_t ReadTicks() {
  asm volatile("cpsid i" ::: "memory");
  std::uint64_t wraps = systick_wraps;
  std::uint32_t current = Reg(kSystCvr);
  if ((Reg(kScbIcsr) & kIcsrPendStSet) != 0U) {
    // The counter wrapped before or after the CVR read: re-read, now surely after it.
    current = Reg(kSystCvr);
    ++wraps;
  }
  asm volatile("cpsie i" ::: "memory");
  return wraps * kTicksPerWrap + (kReload - current);
}

}  // namespace

extern "C" void mdptrack_SysTickHandler() { systick_wraps = systick_wraps + 1U; }

namespace mdptrack::platform {

void InsnCounterStart() {
  if ((Reg(kSystCsr) & kCsrEnable) == 0U) {
    Reg(kSystRvr) = kReload;
    Reg(kSystCvr) = 0U;  // any write clears the counter; it reloads on the next tick
    Reg(kSystCsr) = kCsrEnable | kCsrTickInt | kCsrClkSourceCpu;
  }
  start_ticks = ReadTicks();
}

std::uint64_t InsnCounterElapsed() {
  const std::uint64_t ticks = ReadTicks() - start_ticks;
  constexpr std::uint64_t kDivisor = kSysTickHz << kIcountShift;
  return (ticks * kNsPerSecond + kDivisor / 2U) / kDivisor;
}

std::uint32_t InsnCounterTicksPerInsnMilli() {
  return static_cast<std::uint32_t>(((kSysTickHz << kIcountShift) + kNsPerSecond / 2000U) /
                                    (kNsPerSecond / 1000U));
}

}  // namespace mdptrack::platform

// Exactly 4 instructions per iteration; r0 = iterations (>= 1).
extern "C" __attribute__((naked, noinline)) void mdptrack_CalibrationLoop(std::uint32_t) {
  asm volatile(
      "1:\n\t"
      "nop\n\t"
      "nop\n\t"
      "subs r0, r0, #1\n\t"
      "bne 1b\n\t"
      "bx lr\n\t");
}

namespace mdptrack::platform {

void InsnCounterCalibrationLoop(std::uint32_t iterations) {
  mdptrack_CalibrationLoop(iterations == 0U ? 1U : iterations);
}

}  // namespace mdptrack::platform
