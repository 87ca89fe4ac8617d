# Firmware images. Each folder builds its ELFs with mdptrack_add_firmware().
add_subdirectory(selftest)
add_subdirectory(guide)
add_subdirectory(bench)
