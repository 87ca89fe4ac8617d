# tests/: host tests (CppUTest), fuzzers, and firmware tests in QEMU, all under CTest.
if(MDPTRACK_FIRMWARE)
  add_subdirectory(firmware)
else()
  add_subdirectory(host)
  add_subdirectory(fuzz)
endif()
