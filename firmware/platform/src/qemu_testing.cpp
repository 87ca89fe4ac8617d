// The C seam mdptrack/platform/qemu_testing.h over the platform functions (platform.hpp).
#include "mdptrack/platform/qemu_testing.h"

#include "mdptrack/platform/platform.hpp"

extern "C" {

void mdptrack_qemu_write(const char* text) { mdptrack::platform::Write(text); }

void mdptrack_qemu_write_int(int64_t value) { mdptrack::platform::WriteInt(value); }

void mdptrack_qemu_exit(int status) { mdptrack::platform::Exit(status); }

void mdptrack_qemu_insn_counter_start(void) { mdptrack::platform::InsnCounterStart(); }

uint64_t mdptrack_qemu_insn_elapsed(void) { return mdptrack::platform::InsnCounterElapsed(); }

}  // extern "C"
