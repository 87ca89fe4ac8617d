// Reset handler and vector table for the Cortex-M firmware (M3, M4, M7).
// Reset: enable the FPU when the image is built for one (hard-float ABI), switch thread mode
// to the thread stack (PSP; exceptions keep the MSP handler stack), copy .data from flash, zero
// .bss, enable the configurable faults and the MPU guard at the bottom of the thread stack, run C++
// static constructors, call main(), exit with main's status.
#include <cstdint>

#include "mdptrack/platform/platform.hpp"

// Symbols from linker/mdptrack_layout.ld. Only their addresses are used.
extern "C" {
extern std::uint32_t mdptrack_data_start[];
extern std::uint32_t mdptrack_data_end[];
extern const std::uint32_t mdptrack_data_load[];
extern std::uint32_t mdptrack_bss_start[];
extern std::uint32_t mdptrack_bss_end[];
extern std::uint32_t mdptrack_stack_bottom[];
extern std::uint32_t mdptrack_handler_stack_top[];
extern const std::uint8_t mdptrack_stack_guard_size[];  // absolute symbol: its address is the size
using InitFunction = void (*)();
extern const InitFunction mdptrack_init_array_start[];
extern const InitFunction mdptrack_init_array_end[];

int main();
[[noreturn]] void mdptrack_ResetHandler();
[[noreturn]] void mdptrack_Start();
void mdptrack_FaultEntry();      // faults.cpp
void mdptrack_SysTickHandler();  // insn_counter.cpp
[[noreturn]] void mdptrack_UnexpectedInterrupt();
}

namespace {

// System Control Block registers (ARMv7-M ARM, B3.2).
constexpr std::uintptr_t kScbVtor = 0xE000ED08U;
constexpr std::uintptr_t kScbCcr = 0xE000ED14U;
constexpr std::uintptr_t kScbShcsr = 0xE000ED24U;
constexpr std::uint32_t kShcsrMemFaultEna = 1U << 16;
constexpr std::uint32_t kShcsrBusFaultEna = 1U << 17;
constexpr std::uint32_t kShcsrUsgFaultEna = 1U << 18;
constexpr std::uint32_t kCcrDiv0Trp = 1U << 4;
// MPU (PMSAv7, ARMv7-M ARM B3.5).
constexpr std::uintptr_t kMpuType = 0xE000ED90U;
constexpr std::uintptr_t kMpuCtrl = 0xE000ED94U;
constexpr std::uintptr_t kMpuRnr = 0xE000ED98U;
constexpr std::uintptr_t kMpuRbar = 0xE000ED9CU;
constexpr std::uintptr_t kMpuRasr = 0xE000EDA0U;
constexpr std::uint32_t kMpuCtrlEnable = 1U << 0;
constexpr std::uint32_t kMpuCtrlPrivDefEna = 1U << 2;  // default map for everything else
constexpr std::uint32_t kMpuRasrEnable = 1U << 0;
constexpr std::uint32_t kMpuRasrXn = 1U << 28;  // AP = 0b000: no access at any privilege

volatile std::uint32_t& Reg(std::uintptr_t address) {
  return *reinterpret_cast<volatile std::uint32_t*>(address);
}

// Number of 32-bit words between two linker symbols (end >= start by construction).
std::uintptr_t WordsBetween(const void* start, const void* end) {
  return (reinterpret_cast<std::uintptr_t>(end) - reinterpret_cast<std::uintptr_t>(start)) /
         sizeof(std::uint32_t);
}

// Makes the lowest guard bytes of the thread stack inaccessible (MPU region 0); any other
// address keeps the default memory map. No-op on a core without MPU regions.
void EnableStackGuard() {
  const std::uint32_t region_count = (Reg(kMpuType) >> 8) & 0xFFU;
  if (region_count == 0U) {
    return;
  }
  const std::uint32_t guard_bytes =
      static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(mdptrack_stack_guard_size));
  // RASR.SIZE encodes 2^(SIZE+1) bytes; the guard size is a power of two (>= 32).
  const std::uint32_t size_field = static_cast<std::uint32_t>(31 - __builtin_clz(guard_bytes)) - 1U;
  Reg(kMpuRnr) = 0U;
  Reg(kMpuRbar) =
      static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(mdptrack_stack_bottom));
  Reg(kMpuRasr) = kMpuRasrXn | (size_field << 1) | kMpuRasrEnable;
  Reg(kMpuCtrl) = kMpuCtrlEnable | kMpuCtrlPrivDefEna;
  asm volatile("dsb\n\tisb" ::: "memory");
}

}  // namespace

extern "C" [[noreturn]] void mdptrack_UnexpectedInterrupt() {
  mdptrack::platform::WriteLine("FAULT: unexpected interrupt");
  mdptrack::platform::Exit(3);
}

// Core exceptions 0..15. No device interrupt is ever enabled by the platform, so the table
// stops at SysTick; firmware that enables a device IRQ must extend it.
using VectorEntry = void (*)();
extern "C" __attribute__((section(".vectors"), used))
const VectorEntry mdptrack_vector_table[16] = {
    reinterpret_cast<VectorEntry>(mdptrack_handler_stack_top),  // initial MSP
    mdptrack_ResetHandler,                                      // Reset
    mdptrack_FaultEntry,                                        // NMI
    mdptrack_FaultEntry,                                        // HardFault
    mdptrack_FaultEntry,                                        // MemManage
    mdptrack_FaultEntry,                                        // BusFault
    mdptrack_FaultEntry,                                        // UsageFault
    nullptr,
    nullptr,
    nullptr,
    nullptr,
    mdptrack_UnexpectedInterrupt,  // SVCall
    mdptrack_UnexpectedInterrupt,  // DebugMonitor
    nullptr,
    mdptrack_UnexpectedInterrupt,  // PendSV
    mdptrack_SysTickHandler,       // SysTick
};

// Runs on the MSP (handler stack) out of reset: with an FPU (__ARM_FP: built with -mfpu and
// a hard or softfp float ABI) grant full access to CP10/CP11 in CPACR first, because the
// compiler may use VFP registers in any function from here on (the hard-float ABI passes
// floats in them) and an access while they are disabled is a UsageFault (NOCP); then point
// PSP at the thread stack, make thread mode use it (CONTROL.SPSEL = 1), and continue in
// mdptrack_Start on the new stack. Naked, because no compiler-made frame may straddle the
// stack switch.
extern "C" __attribute__((naked)) void mdptrack_ResetHandler() {
  asm volatile(
#if defined(__ARM_FP)
      "ldr r0, =0xE000ED88\n\t"  // SCB CPACR (ARMv7-M ARM B3.2.20)
      "ldr r1, [r0]\n\t"
      "orr r1, r1, #0x00F00000\n\t"  // CP10 and CP11: full access
      "str r1, [r0]\n\t"
      "dsb\n\t"
      "isb\n\t"
#endif
      "ldr r0, =mdptrack_stack_top\n\t"
      "msr psp, r0\n\t"
      "movs r0, #2\n\t"
      "msr control, r0\n\t"
      "isb\n\t"
      "b mdptrack_Start\n\t"
      ".ltorg\n\t");
}

extern "C" [[noreturn]] void mdptrack_Start() {
  // Loops are bounded by the section sizes the linker computed.
  const std::uintptr_t data_words = WordsBetween(mdptrack_data_start, mdptrack_data_end);
  for (std::uintptr_t i = 0; i < data_words; ++i) {
    mdptrack_data_start[i] = mdptrack_data_load[i];
  }
  const std::uintptr_t bss_words = WordsBetween(mdptrack_bss_start, mdptrack_bss_end);
  for (std::uintptr_t i = 0; i < bss_words; ++i) {
    mdptrack_bss_start[i] = 0U;
  }

  Reg(kScbVtor) =
      static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(mdptrack_vector_table));
  // Report MemManage, BusFault and UsageFault as themselves (not escalated to HardFault), and
  // trap integer division by zero instead of silently returning 0.
  Reg(kScbShcsr) = Reg(kScbShcsr) | kShcsrMemFaultEna | kShcsrBusFaultEna | kShcsrUsgFaultEna;
  Reg(kScbCcr) = Reg(kScbCcr) | kCcrDiv0Trp;
  asm volatile("dsb\n\tisb" ::: "memory");
  EnableStackGuard();

  const std::uintptr_t init_count = (reinterpret_cast<std::uintptr_t>(mdptrack_init_array_end) -
                                     reinterpret_cast<std::uintptr_t>(mdptrack_init_array_start)) /
                                    sizeof(InitFunction);
  for (std::uintptr_t i = 0; i < init_count; ++i) {
    mdptrack_init_array_start[i]();
  }

  mdptrack::platform::Exit(main());
}
