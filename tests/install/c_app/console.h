/* The test driver's console: QEMU's semihosting console (console_qemu.c) or stdout on the
 * host (console_host.c), so that main.c is the same file on both. */
#ifndef CONSOLE_H_
#define CONSOLE_H_

#include <stdint.h>

void console_write(const char* text);
void console_write_int(int64_t value);

#endif /* CONSOLE_H_ */
