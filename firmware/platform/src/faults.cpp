// Fault handlers: report the fault and the stacked registers on the console, then exit with
// status kFaultExitStatus so the QEMU test fails.
#include <cstdint>

#include "mdptrack/platform/platform.hpp"

namespace {

/// Exit status of a firmware that took a fault (distinct from a test's own failure, 1).
constexpr int kFaultExitStatus = 3;

constexpr std::uintptr_t kScbCfsr = 0xE000ED28U;
constexpr std::uintptr_t kScbHfsr = 0xE000ED2CU;
constexpr std::uintptr_t kScbMmfar = 0xE000ED34U;
constexpr std::uintptr_t kScbBfar = 0xE000ED38U;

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
  mdptrack::platform::Write("FAULT: ");
  mdptrack::platform::Write(FaultName(ipsr & 0x1FFU));
  WriteField(" pc=", frame[6]);
  WriteField(" lr=", frame[5]);
  WriteField(" xpsr=", frame[7]);
  WriteField(" cfsr=", ReadReg(kScbCfsr));
  WriteField(" hfsr=", ReadReg(kScbHfsr));
  WriteField(" mmfar=", ReadReg(kScbMmfar));
  WriteField(" bfar=", ReadReg(kScbBfar));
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
