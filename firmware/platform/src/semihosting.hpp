// ARM semihosting calls (internal to mdptrack_platform).
// A call is `bkpt 0xab` with the operation in r0 and a pointer to its argument block in r1;
// the result comes back in r0. QEMU serves them with -semihosting-config enable=on.
#pragma once

#include <cstdint>

namespace mdptrack::platform::semihosting {

/// Semihosting operation numbers (ARM "Semihosting for AArch32 and AArch64", v2).
enum class Op : std::uint32_t {
  kOpen = 0x01,
  kWrite = 0x05,
  kRead = 0x06,
  kExit = 0x18,
  kExitExtended = 0x20,
};

/// ADP_Stopped_ApplicationExit: the reason code for a normal program exit.
inline constexpr std::uint32_t kApplicationExit = 0x20026;

/// Issues one semihosting call; `block` points to the call's argument words.
inline std::int32_t Call(Op op, const void* block) {
  register std::uint32_t r0 asm("r0") = static_cast<std::uint32_t>(op);
  register const void* r1 asm("r1") = block;
  asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return static_cast<std::int32_t>(r0);
}

}  // namespace mdptrack::platform::semihosting
