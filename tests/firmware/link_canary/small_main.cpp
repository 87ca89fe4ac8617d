// Link canary: a minimal firmware, linked with a too-small stack reservation by the
// link.stack_too_small test, which expects the linker script's ASSERT to reject it.
int main() { return 0; }
