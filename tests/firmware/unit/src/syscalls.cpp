// The minimum newlib syscall layer for the firmware unit-test images (never for lib/ or the
// product firmware, which link no heap): a heap between the end of .bss and the end of RAM
// for the tests' std::vector and friends, and stdout/stderr on the semihosting console for
// their printf lines. Everything else fails with an error code.
#include <sys/stat.h>

#include <cerrno>
#include <cstddef>
#include <cstdint>

#include "mdptrack/platform/platform.hpp"

extern "C" {
// linker/mdptrack_layout.ld: end of .bss. The heap starts there.
extern std::uint8_t mdptrack_bss_end[];
// tests/firmware/unit/CMakeLists.txt: --defsym to the end of the board's RAM region.
extern std::uint8_t mdptrack_fwunit_heap_end[];

void* _sbrk(std::ptrdiff_t increment);
int _write(int fd, const char* data, int length);
int _read(int fd, char* data, int length);
int _close(int fd);
int _fstat(int fd, struct stat* st);
int _isatty(int fd);
int _lseek(int fd, int offset, int whence);
int _kill(int pid, int sig);
int _getpid();
[[noreturn]] void _exit(int status);
}

namespace {
constinit std::uintptr_t g_heap_used_bytes = 0;
}  // namespace

extern "C" void* _sbrk(std::ptrdiff_t increment) {
  const auto start = reinterpret_cast<std::uintptr_t>(mdptrack_bss_end);
  const auto end = reinterpret_cast<std::uintptr_t>(mdptrack_fwunit_heap_end);
  const std::uintptr_t old_top = start + g_heap_used_bytes;
  if (increment < 0 ? static_cast<std::uintptr_t>(-increment) > g_heap_used_bytes
                    : static_cast<std::uintptr_t>(increment) > end - old_top) {
    // Reported here: the allocation then fails (operator new aborts: exit status 1).
    mdptrack::platform::Write("unit: heap exhausted: ");
    mdptrack::platform::WriteInt(increment);
    mdptrack::platform::Write(" more bytes requested, ");
    mdptrack::platform::WriteUint(end - old_top);
    mdptrack::platform::WriteLine(" left");
    errno = ENOMEM;
    return reinterpret_cast<void*>(-1);  // NOLINT: sbrk's documented failure value
  }
  g_heap_used_bytes = increment < 0 ? g_heap_used_bytes - static_cast<std::uintptr_t>(-increment)
                                    : g_heap_used_bytes + static_cast<std::uintptr_t>(increment);
  return reinterpret_cast<void*>(old_top);
}

extern "C" int _write(int fd, const char* data, int length) {
  if ((fd != 1 && fd != 2) || length < 0) {
    errno = EBADF;
    return -1;
  }
  mdptrack::platform::Write(data, static_cast<std::size_t>(length));
  return length;
}

extern "C" int _read(int, char*, int) {
  errno = EBADF;
  return -1;
}
extern "C" int _close(int) {
  errno = EBADF;
  return -1;
}
extern "C" int _fstat(int fd, struct stat* st) {
  if (st == nullptr) return -1;
  st->st_mode = (fd >= 0 && fd <= 2) ? S_IFCHR : 0;
  return 0;
}
extern "C" int _isatty(int fd) { return (fd >= 0 && fd <= 2) ? 1 : 0; }
extern "C" int _lseek(int, int, int) {
  errno = ESPIPE;
  return -1;
}
extern "C" int _kill(int, int) {
  errno = EINVAL;
  return -1;
}
extern "C" int _getpid() { return 1; }
// abort() and exit() end here: the firmware exits with that status (abort: 134).
extern "C" void _exit(int status) { mdptrack::platform::Exit(status); }
