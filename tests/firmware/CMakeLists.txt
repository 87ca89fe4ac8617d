# firmware tests in QEMU
