# Platform self-test firmware and the four firmware that must fail (exit 1, fault, stack overflow, hang) (tests in tests/firmware).
mdptrack_add_firmware(selftest SOURCES selftest.cpp LIBS mdptrack)
mdptrack_add_firmware(selftest_fail SOURCES selftest_fail.cpp)
mdptrack_add_firmware(selftest_fault SOURCES selftest_fault.cpp)
mdptrack_add_firmware(selftest_hang SOURCES selftest_hang.cpp)
mdptrack_add_firmware(selftest_stack_overflow SOURCES selftest_stack_overflow.cpp)
