/* The C seam of mdptrack::qemu_testing: what a firmware test running under qemu-system-arm
 * (netduinoplus2, mps2-an385, mps2-an500) needs besides its own code. The library also holds
 * the startup (reset handler, vector table, .data/.bss init, FPU enable, MPU stack guard) and
 * the fault handlers; link it with the board's linker script (the installed target adds it).
 * The console is ARM semihosting: QEMU's stdin and stdout. C++ code may use
 * mdptrack/platform/platform.hpp instead, the same functions in namespace mdptrack::platform. */
#ifndef MDPTRACK_PLATFORM_QEMU_TESTING_H_
#define MDPTRACK_PLATFORM_QEMU_TESTING_H_

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Writes the NUL-terminated text to the console (QEMU's stdout). No-op on NULL. */
void mdptrack_qemu_write(const char* text);

/* Writes value in decimal, with a leading '-' when negative. */
void mdptrack_qemu_write_int(int64_t value);

/* Ends the program: QEMU exits with status (0 = pass). Returning from main does the same. */
void mdptrack_qemu_exit(int status) __attribute__((noreturn));

/* Starts the instruction counter; exact only under `qemu-system-arm -icount shift=7` (the
 * ICOUNT option of mdptrack_add_qemu_test). */
void mdptrack_qemu_insn_counter_start(void);

/* Instructions executed since mdptrack_qemu_insn_counter_start(), about 25 of them the
 * counter's own. */
uint64_t mdptrack_qemu_insn_elapsed(void);

#ifdef __cplusplus
}
#endif

#endif /* MDPTRACK_PLATFORM_QEMU_TESTING_H_ */
