// Semihosting console: ":tt" opened for reading (host stdin) and writing (host stdout),
// SYS_WRITE / SYS_READ on those handles, and exit through SYS_EXIT_EXTENDED.
#include <cstddef>
#include <cstdint>
#include <limits>

#include "mdptrack/platform/platform.hpp"
#include "semihosting.hpp"

namespace mdptrack::platform {
namespace {

namespace sh = semihosting;

/// SYS_OPEN modes (fopen equivalents): 0 = "r", 4 = "w".
constexpr std::uint32_t kModeRead = 0;
constexpr std::uint32_t kModeWrite = 4;
constexpr std::int32_t kNoHandle = -1;

std::int32_t stdin_handle = kNoHandle;
std::int32_t stdout_handle = kNoHandle;

std::int32_t OpenConsole(std::uint32_t mode) {
  static constexpr char kName[] = ":tt";
  const std::uint32_t block[3] = {
      static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(kName)), mode,
      sizeof(kName) - 1U};
  return sh::Call(sh::Op::kOpen, block);
}

std::int32_t StdoutHandle() {
  if (stdout_handle == kNoHandle) {
    stdout_handle = OpenConsole(kModeWrite);
  }
  return stdout_handle;
}

std::int32_t StdinHandle() {
  if (stdin_handle == kNoHandle) {
    stdin_handle = OpenConsole(kModeRead);
  }
  return stdin_handle;
}

/// Reads one byte. Returns 1 when a byte was read, 0 at end of input, -1 on error.
int ReadByte(std::int32_t handle, char* byte) {
  const std::uint32_t block[3] = {
      static_cast<std::uint32_t>(handle),
      static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(byte)), 1U};
  // SYS_READ returns the number of bytes NOT read: 0 = the byte arrived, 1 = end of input.
  const std::int32_t not_read = sh::Call(sh::Op::kRead, block);
  if (not_read == 0) {
    return 1;
  }
  return not_read == 1 ? 0 : -1;
}

// Longest decimal uint64 is 20 digits, plus sign.
constexpr std::size_t kNumberBufferBytes = 24;

}  // namespace

void Write(const char* data, std::size_t length_bytes) {
  if (data == nullptr || length_bytes == 0U) {
    return;
  }
  const std::int32_t handle = StdoutHandle();
  if (handle < 0) {
    return;
  }
  const std::uint32_t block[3] = {
      static_cast<std::uint32_t>(handle),
      static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(data)),
      static_cast<std::uint32_t>(length_bytes)};
  static_cast<void>(sh::Call(sh::Op::kWrite, block));
}

void Write(const char* text) {
  if (text == nullptr) {
    return;
  }
  // Bounded by the console's purpose: no single message is longer than 64 KiB.
  constexpr std::size_t kMaxTextBytes = 65536;
  std::size_t length_bytes = 0;
  while (length_bytes < kMaxTextBytes && text[length_bytes] != '\0') {
    ++length_bytes;
  }
  Write(text, length_bytes);
}

void WriteLine(const char* text) {
  Write(text);
  Write("\n", 1U);
}

void WriteUint(std::uint64_t value) {
  char digits[kNumberBufferBytes];
  std::size_t first = kNumberBufferBytes;
  do {  // at most 20 iterations: a uint64 has at most 20 decimal digits
    --first;
    digits[first] = static_cast<char>('0' + static_cast<int>(value % 10U));
    value /= 10U;
  } while (value != 0U && first > 0U);
  Write(&digits[first], kNumberBufferBytes - first);
}

void WriteInt(std::int64_t value) {
  if (value < 0) {
    Write("-", 1U);
    // Negate in unsigned arithmetic so INT64_MIN is exact.
    WriteUint(0U - static_cast<std::uint64_t>(value));
    return;
  }
  WriteUint(static_cast<std::uint64_t>(value));
}

void WriteHex32(std::uint32_t value) {
  static constexpr char kHexDigits[] = "0123456789abcdef";
  char text[10] = {'0', 'x'};
  for (std::size_t i = 0; i < 8U; ++i) {
    const std::uint32_t nibble = (value >> (28U - 4U * i)) & 0xFU;
    text[2U + i] = kHexDigits[nibble];
  }
  Write(text, sizeof(text));
}

void WriteKeyValue(const char* key, std::int64_t value) {
  Write(key);
  Write(": ", 2U);
  WriteInt(value);
  Write("\n", 1U);
}

void WriteKeyValueX100(const char* key, std::uint64_t value_x100) {
  Write(key);
  Write(": ", 2U);
  WriteUint(value_x100 / 100U);
  Write(value_x100 % 100U < 10U ? ".0" : ".");
  WriteUint(value_x100 % 100U);
  Write("\n", 1U);
}

ReadLineResult ReadLine(char* buffer, std::size_t capacity_bytes) {
  if (buffer == nullptr || capacity_bytes == 0U) {
    return {ReadLineStatus::kError, 0U};
  }
  buffer[0] = '\0';
  const std::int32_t handle = StdinHandle();
  if (handle < 0) {
    return {ReadLineStatus::kError, 0U};
  }
  std::size_t stored_bytes = 0;
  std::size_t seen_bytes = 0;
  bool truncated = false;
  // One iteration per input byte; a line longer than SIZE_MAX bytes cannot exist.
  while (seen_bytes < std::numeric_limits<std::size_t>::max()) {
    char byte = '\0';
    const int got = ReadByte(handle, &byte);
    if (got < 0) {
      buffer[stored_bytes] = '\0';
      return {ReadLineStatus::kError, stored_bytes};
    }
    if (got == 0) {
      if (seen_bytes == 0U) {
        return {ReadLineStatus::kEof, 0U};
      }
      break;
    }
    ++seen_bytes;
    if (byte == '\n') {
      break;
    }
    if (stored_bytes + 1U < capacity_bytes) {
      buffer[stored_bytes] = byte;
      ++stored_bytes;
    } else {
      truncated = true;
    }
  }
  if (!truncated && stored_bytes > 0U && buffer[stored_bytes - 1U] == '\r') {
    --stored_bytes;
  }
  buffer[stored_bytes] = '\0';
  return {truncated ? ReadLineStatus::kTruncated : ReadLineStatus::kOk, stored_bytes};
}

void Exit(int status) {
  const std::uint32_t block[2] = {sh::kApplicationExit, static_cast<std::uint32_t>(status)};
  static_cast<void>(sh::Call(sh::Op::kExitExtended, block));
  // Only reached if the host lacks SYS_EXIT_EXTENDED: plain SYS_EXIT can report only
  // success or failure.
  const std::uint32_t reason = status == 0 ? sh::kApplicationExit : 0x20023U;  // RunTimeError
  static_cast<void>(sh::Call(sh::Op::kExit, reinterpret_cast<const void*>(reason)));
  while (true) {
    asm volatile("wfi");
  }
}

}  // namespace mdptrack::platform
