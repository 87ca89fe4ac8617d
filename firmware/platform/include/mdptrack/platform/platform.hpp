// The platform seam of mdptrack firmware: console, exit, instruction counter, and the
// measurements the benchmarks share (stack painting, the image's footprint).
//
// A handful of small functions that firmware/platform implements for Cortex-M under QEMU
// (ARM semihosting for the console and exit, SysTick for the counter, the linker script's
// symbols for the stacks and the image). The header has no target-specific content, so a host
// build may provide the same functions.
#pragma once

#include <cstddef>
#include <cstdint>

namespace mdptrack::platform {

/// Writes `length_bytes` bytes of `data` to the console (host stdout). No-op on nullptr.
void Write(const char* data, std::size_t length_bytes);

/// Writes the NUL-terminated `text` to the console. No-op on nullptr.
void Write(const char* text);

/// Writes `text` followed by '\n'.
void WriteLine(const char* text);

/// Writes `value` in decimal.
void WriteUint(std::uint64_t value);

/// Writes `value` in decimal, with a leading '-' when negative.
void WriteInt(std::int64_t value);

/// Writes `value` as "0x" followed by exactly 8 lower-case hex digits.
void WriteHex32(std::uint32_t value);

/// Writes one benchmark line "`key`: `value`\n" (the project's `key: value` format).
void WriteKeyValue(const char* key, std::int64_t value);

/// Writes "`key`: i.dd\n", `value_x100` / 100 with two decimals (a percentage, a mean).
void WriteKeyValueX100(const char* key, std::uint64_t value_x100);

/// Outcome of ReadLine.
enum class ReadLineStatus : std::uint8_t {
  kOk,         ///< a whole line was read (terminated by '\n', or by end of input)
  kTruncated,  ///< the line did not fit: its first capacity-1 bytes are kept, the rest of
               ///< the line (through its '\n') is consumed and dropped
  kEof,        ///< end of input before any byte of a new line; buffer holds ""
  kError,      ///< bad arguments (nullptr or capacity 0) or a host read error
};

/// Result of ReadLine: status and the number of bytes stored (excluding the NUL).
struct ReadLineResult {
  ReadLineStatus status;
  std::size_t length_bytes;
};

/// Reads one line from the console (host stdin) into `buffer`, which holds `capacity_bytes`
/// bytes including the terminating NUL. The '\n' (and a '\r' right before it) is not stored.
/// On success and on kTruncated/kEof the buffer is NUL-terminated; on kError with a valid
/// buffer it holds "". Reads at most one line; never reads past its '\n'.
[[nodiscard]] ReadLineResult ReadLine(char* buffer, std::size_t capacity_bytes);

/// Ends the program: QEMU exits with `status` (0 = success). Never returns.
[[noreturn]] void Exit(int status);

/// Starts (or restarts) the instruction counter. Needs `qemu-system-arm -icount shift=N` with
/// the N the firmware was built for (MDPTRACK_ICOUNT_SHIFT); without -icount the count is
/// wall-clock based and meaningless.
void InsnCounterStart();

/// Instructions executed since the last InsnCounterStart(), including the counter's own
/// overhead (about 25 instructions) and its SysTick wrap interrupt (5 instructions per 2^24
/// SysTick ticks: every ~780k instructions at 168 MHz, ~5.2M at 25 MHz). Valid up to about
/// 8e8 instructions at 168 MHz (the tick-to-instruction product must fit in 64 bits).
[[nodiscard]] std::uint64_t InsnCounterElapsed();

/// Runs the calibration loop: a hand-written loop of exactly 4 instructions per iteration
/// (nop, nop, subs, bne) plus a fixed entry/exit cost of a few instructions. `iterations` 0 is
/// run as 1. Used to check the instruction counter's scale: the difference of two runs is
/// exactly 4 * (difference of iterations) instructions.
void InsnCounterCalibrationLoop(std::uint32_t iterations);

/// Instructions per iteration of InsnCounterCalibrationLoop.
inline constexpr std::uint32_t kCalibrationLoopInsnPerIteration = 4;

/// SysTick ticks per instruction under -icount, times 1000 (e.g. 21504 at 168 MHz, N = 7).
[[nodiscard]] std::uint32_t InsnCounterTicksPerInsnMilli();

/// The caller's stack pointer (a leaf call: sp as it was at the call).
[[nodiscard]] std::uintptr_t StackPointer();

/// A painted stretch of the free thread stack (see PaintStack).
struct StackPaint {
  std::uintptr_t base_sp = 0;      ///< Use is measured down from this stack pointer.
  std::uintptr_t painted_top = 0;  ///< One past the highest painted word.
};

/// Stack painting: fills the free thread stack, from the top of the MPU guard up to just
/// below this call's frame (a 64-byte margin), with a pattern, so that StackUsedBytes can
/// find the deepest word the code run afterwards wrote. `base_sp`: pass StackPointer() of the
/// frame the use is counted from. Bounded by the stack size / 4 words.
[[nodiscard]] StackPaint PaintStack(std::uintptr_t base_sp);

/// Bytes from paint.base_sp down to the lowest painted word that no longer holds the pattern
/// (down to painted_top if none was touched). Bounded by the stack size / 4 words.
[[nodiscard]] std::uint32_t StackUsedBytes(const StackPaint& paint);

/// Bytes of thread stack between `sp` and the top of the MPU guard below it.
[[nodiscard]] std::uint32_t StackRoomBytes(std::uintptr_t sp);

/// The linked image's footprint, from the linker script's symbols.
struct ImageFootprint {
  std::uint32_t flash_bytes;           ///< Vector table to the end of flash use: code, rodata,
                                       ///< tables and the .data load image.
  std::uint32_t ram_bytes;             ///< Static RAM: .data + .bss.
  std::uint32_t stack_reserved_bytes;  ///< Thread stack (with its guard) + exception stack.
};

/// This image's footprint.
[[nodiscard]] ImageFootprint ImageFootprintBytes();

}  // namespace mdptrack::platform
