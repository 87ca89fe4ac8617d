/* The console on the MCU: mdptrack::qemu_testing's semihosting console. */
#include "console.h"

#include "mdptrack/platform/qemu_testing.h"

void console_write(const char* text) { mdptrack_qemu_write(text); }

void console_write_int(int64_t value) { mdptrack_qemu_write_int(value); }
