// Fault handlers: report the fault and the stacked registers on the console, then exit with
// status kFaultExitStatus so the QEMU test fails. They run on the handler stack (MSP), so a
// thread stack overflow (MemManage at the MPU guard) is still reported.
#include <cstdint>

#include "mdptrack/platform/platform.hpp"

extern "C" {
extern const std::uint8_t mdptrack_stack_bottom[];
extern const std::uint8_t mdptrack_stack_top[];
extern const std::uint8_t mdptrack_handler_stack_bottom[];
extern const std::uint8_t mdptrack_handler_stack_top[];
extern const std::uint8_t mdptrack_stack_guard_size[];  // absolute symbol: its address is the size
}

namespace {

/// Exit status of a firmware that took a fault (distinct from a test's own failure, 1).
constexpr int kFaultExitStatus = 3;

constexpr std::uintptr_t kScbCfsr = 0xE000ED28U;
constexpr std::uintptr_t kScbHfsr = 0xE000ED2CU;
constexpr std::uintptr_t kScbMmfar = 0xE000ED34U;
constexpr std::uintptr_t kScbBfar = 0xE000ED38U;
constexpr std::uint32_t kCfsrMStkErr = 1U << 4;    // MemManage fault on exception stacking
constexpr std::uint32_t kCfsrMmarValid = 1U << 7;  // MMFAR holds the faulting address
constexpr std::uint32_t kCfsrStkErr = 1U << 12;    // BusFault on exception stacking
constexpr std::uintptr_t kFrameBytes = 8U * sizeof(std::uint32_t);

std::uintptr_t Address(const void* p) { return reinterpret_cast<std::uintptr_t>(p); }

// True if the 8-word exception frame at `frame` lies inside a usable stack: the thread stack
// above its guard, or the handler stack. A frame anywhere else (e.g. in the guard after an
// overflow) must not be read: that would fault again inside the handler.
bool FrameReadable(std::uintptr_t frame) {
  const std::uintptr_t thread_low =
      Address(mdptrack_stack_bottom) + Address(mdptrack_stack_guard_size);
  const bool in_thread = frame >= thread_low && frame + kFrameBytes <= Address(mdptrack_stack_top);
  const bool in_handler = frame >= Address(mdptrack_handler_stack_bottom) &&
                          frame + kFrameBytes <= Address(mdptrack_handler_stack_top);
  return (frame % 4U) == 0U && (in_thread || in_handler);
}

// True if the fault is the thread stack running into (or stacking onto) its guard.
bool IsStackOverflow(std::uint32_t cfsr, std::uint32_t mmfar, std::uintptr_t frame) {
  const std::uintptr_t guard_low = Address(mdptrack_stack_bottom);
  const std::uintptr_t guard_high = guard_low + Address(mdptrack_stack_guard_size);
  const bool address_in_guard =
      (cfsr & kCfsrMmarValid) != 0U && mmfar >= guard_low && mmfar < guard_high;
  const bool stacking_failed = (cfsr & (kCfsrMStkErr | kCfsrStkErr)) != 0U;
  return address_in_guard || (stacking_failed && frame < guard_high);
}

std::uint32_t ReadReg(std::uintptr_t address) {
  return *reinterpret_cast<const volatile std::uint32_t*>(address);
}

const char* FaultName(std::uint32_t exception_number) {
  switch (exception_number) {
    case 2:
      return "NMI";
    case 3:
      return "HardFault";
    case 4:
      return "MemManage";
    case 5:
      return "BusFault";
    case 6:
      return "UsageFault";
    default:
      return "UnknownFault";
  }
}

void WriteField(const char* name, std::uint32_t value) {
  mdptrack::platform::Write(name);
  mdptrack::platform::WriteHex32(value);
}

}  // namespace

// Called by mdptrack_FaultEntry with the exception stack frame:
// frame[0..3] = r0..r3, [4] = r12, [5] = lr, [6] = return address (pc), [7] = xPSR.
extern "C" [[noreturn]] void mdptrack_FaultReport(const std::uint32_t* frame) {
  std::uint32_t ipsr = 0;
  asm volatile("mrs %0, ipsr" : "=r"(ipsr));
  const std::uintptr_t frame_address = Address(frame);
  const std::uint32_t cfsr = ReadReg(kScbCfsr);
  const std::uint32_t mmfar = ReadReg(kScbMmfar);
  mdptrack::platform::Write("FAULT: ");
  mdptrack::platform::Write(FaultName(ipsr & 0x1FFU));
  if (FrameReadable(frame_address)) {
    WriteField(" pc=", frame[6]);
    WriteField(" lr=", frame[5]);
    WriteField(" xpsr=", frame[7]);
  } else {
    WriteField(" frame-unreadable sp=", static_cast<std::uint32_t>(frame_address));
  }
  WriteField(" cfsr=", cfsr);
  WriteField(" hfsr=", ReadReg(kScbHfsr));
  WriteField(" mmfar=", mmfar);
  WriteField(" bfar=", ReadReg(kScbBfar));
  if (IsStackOverflow(cfsr, mmfar, frame_address)) {
    mdptrack::platform::Write(" (stack overflow)");
  }
  mdptrack::platform::Write("\n");
  mdptrack::platform::Exit(kFaultExitStatus);
}

// Common entry of NMI, HardFault, MemManage, BusFault and UsageFault: pass the stack frame
// of the interrupted context (MSP or PSP, from EXC_RETURN bit 2) to mdptrack_FaultReport.
extern "C" __attribute__((naked)) void mdptrack_FaultEntry() {
  asm volatile(
      "tst lr, #4\n\t"
      "ite eq\n\t"
      "mrseq r0, msp\n\t"
      "mrsne r0, psp\n\t"
      "b mdptrack_FaultReport\n\t");
}
