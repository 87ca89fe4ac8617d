// Link canary: a .bss array one byte larger than the board's whole RAM region
// (MDPTRACK_RAM_BYTES), which the link.ram_overflow test expects the link to reject.
#include <cstddef>

namespace {
unsigned char too_large_buffer[MDPTRACK_RAM_BYTES + 1];
}

int main() {
  volatile unsigned char* buffer = too_large_buffer;
  buffer[MDPTRACK_RAM_BYTES] = 1;
  return buffer[0];
}
