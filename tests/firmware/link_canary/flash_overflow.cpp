// Link canary: a flash-resident table one byte larger than the board's whole flash region
// (MDPTRACK_FLASH_BYTES), which the link.flash_overflow test expects the link to reject.
#include <cstddef>

__attribute__((section(".tables.link_canary"), used))
const unsigned char kTooLargeTable[MDPTRACK_FLASH_BYTES + 1] = {1};

int main() { return static_cast<int>(kTooLargeTable[0]); }
