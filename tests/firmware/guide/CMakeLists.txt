# Tests of the guide firmware (firmware/apps/guide), firmware presets only:
#   fw.guide.protocol      guide.elf on guide_input.txt: replies and error reasons per line
#   fw.guide.fault_table   boot self-test on a truncated table: every reply is the fault
#   fw.guide.fault_golden  ... on a wrong golden decision
#   fw.guide.lookup_runs   guide_lookup.elf answers the same input
#   gate.guide.size        guide.elf flash <= 128 KiB and static RAM <= 64 KiB
#   gate.guide.size_canary the same gate with a 1-byte budget must fail (the gate can fail)
#   fw.guide_bench         the budget benchmark firmware/apps/bench/guide_bench.cpp (fails
#                          over flash/RAM budget or stack guard)
#   fw.e2e                 the host e2e test (MDPTRACK_HOST_E2E_BINARY, default
#                          build/host/bin/e2e_test, group E2eQemu) on this
#                          build's guide ELFs; SKIPPED when the host build is missing
set(expect_script ${CMAKE_CURRENT_SOURCE_DIR}/guide_expect.cmake)
function(mdptrack_guide_expect_test name elf input expect)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DQEMU=${MDPTRACK_QEMU} -DMACHINE=${MDPTRACK_QEMU_MACHINE}
      -DELF=$<TARGET_FILE:${elf}> -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/${input}
      -DEXPECT=${CMAKE_CURRENT_SOURCE_DIR}/${expect} -P ${expect_script})
  set_tests_properties(${name} PROPERTIES TIMEOUT 90 LABELS "firmware;qemu")
endfunction()
mdptrack_guide_expect_test(fw.guide.protocol guide guide_input.txt guide_expect.txt)
mdptrack_guide_expect_test(fw.guide.lookup_runs guide_lookup guide_input.txt guide_expect.txt)
mdptrack_guide_expect_test(fw.guide.fault_table guide_fault_1 fault_input.txt
  fault_table_expect.txt)
mdptrack_guide_expect_test(fw.guide.fault_golden guide_fault_2 fault_input.txt
  fault_golden_expect.txt)

set(size_script ${PROJECT_SOURCE_DIR}/firmware/apps/bench/size_gate.cmake)
add_test(NAME gate.guide.size
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DELF=$<TARGET_FILE:guide> -DFLASH_BUDGET=131072
    -DRAM_BUDGET=65536 -P ${size_script})
add_test(NAME gate.guide.size_canary
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DELF=$<TARGET_FILE:guide> -DFLASH_BUDGET=1
    -DRAM_BUDGET=1 -P ${size_script})
set_tests_properties(gate.guide.size_canary PROPERTIES WILL_FAIL TRUE)
set_tests_properties(gate.guide.size gate.guide.size_canary PROPERTIES TIMEOUT 30
  LABELS "firmware;gate")

mdptrack_add_qemu_test(NAME fw.guide_bench ELF guide_bench ICOUNT TIMEOUT 300
  STDIN paper_requests.txt)

# The closed-loop e2e test lives in the host build (tests/host/e2e); run_all builds the host
# preset first, so its binary is there. Exit 77 = SKIPPED. MDPTRACK_HOST_E2E_BINARY points a
# firmware tree at another host tree's binary (a developer's own build directory).
set(MDPTRACK_HOST_E2E_BINARY ${PROJECT_SOURCE_DIR}/build/host/bin/e2e_test CACHE FILEPATH
  "Host e2e_test binary that fw.e2e runs on this build's guide ELFs")
set(e2e_binary ${MDPTRACK_HOST_E2E_BINARY})
add_test(NAME fw.e2e
  COMMAND sh -c "if [ -x \"$0\" ]; then exec \"$0\" -v -g E2eQemu; else echo \"SKIP: no host e2e binary $0 (build the host preset first)\"; exit 77; fi"
    ${e2e_binary})
set_tests_properties(fw.e2e PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS "firmware;qemu;e2e"
  ENVIRONMENT "MDPTRACK_GUIDE_ELF=$<TARGET_FILE:guide>;MDPTRACK_QEMU_MACHINE=${MDPTRACK_QEMU_MACHINE}")
