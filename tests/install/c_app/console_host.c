/* The console on the host: stdout. */
#include <stdio.h>

#include "console.h"

void console_write(const char* text) { fputs(text, stdout); }

void console_write_int(int64_t value) { printf("%lld", (long long)value); }
