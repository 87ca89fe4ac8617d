# Firmware tests, registered only in the firmware presets (f405, m3, m7):
#   fw.selftest        platform self-test in QEMU (-icount, stdin from selftest_stdin.txt)
#   fw.fail            a firmware exiting with status 1: WILL_FAIL (a failing firmware fails)
#   fw.fault           a firmware hitting a UsageFault: WILL_FAIL (faults exit non-zero)
#   fw.fault_report    the same firmware: its report names the fault, PC and CFSR
#   nm_guard.lib       the nm guard on the target archive of lib/ (mdptrack)
#   nm_guard.canary    the nm guard on a canary calling malloc and using float: WILL_FAIL
#   nm_guard.canary_report  ... and the guard names exactly those symbols
mdptrack_add_qemu_test(NAME fw.selftest ELF selftest ICOUNT TIMEOUT 120 STDIN selftest_stdin.txt)
mdptrack_add_qemu_test(NAME fw.fail ELF selftest_fail WILL_FAIL)
mdptrack_add_qemu_test(NAME fw.fault ELF selftest_fault WILL_FAIL)
mdptrack_add_qemu_test(NAME fw.fault_report ELF selftest_fault)
# Passes on the output alone (the exit status is checked by fw.fault): UsageFault with
# CFSR.UNDEFINSTR (bit 16) set and a stacked PC inside the image.
set_tests_properties(fw.fault_report PROPERTIES
  PASS_REGULAR_EXPRESSION "FAULT: UsageFault pc=0x[0-9a-f]+ lr=0x[0-9a-f]+ xpsr=0x[0-9a-f]+ cfsr=0x00010000")

mdptrack_add_nm_guard(NAME nm_guard.lib LIBRARY mdptrack)

# The canary is never linked into firmware: it exists to prove the guard can fail.
add_library(mdptrack_nm_canary STATIC nm_canary/nm_canary.cpp)
target_link_libraries(mdptrack_nm_canary PRIVATE mdptrack_embedded)
mdptrack_add_nm_guard(NAME nm_guard.canary LIBRARY mdptrack_nm_canary WILL_FAIL)
mdptrack_add_nm_guard(NAME nm_guard.canary_report LIBRARY mdptrack_nm_canary)
set_tests_properties(nm_guard.canary_report PROPERTIES
  PASS_REGULAR_EXPRESSION "nm-guard: 2 forbidden symbol\\(s\\): __aeabi_fmul malloc")
