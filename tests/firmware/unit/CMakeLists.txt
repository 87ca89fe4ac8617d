# Firmware unit tests: the portable lib/ unit tests of tests/host/<unit>/ (the same source
# files the host runs under CppUTest) built against the CppUTest-compatible shim in include/
# and run in QEMU as fw.unit.<unit> (see README.md).
set(MDPTRACK_HOST_TESTS_DIR ${PROJECT_SOURCE_DIR}/tests/host)

# The shim: registry, checks and runner, main(), and the test images' syscall layer (heap from
# the end of .bss to the end of RAM, stdout on the console). An OBJECT library so the
# syscalls are linked as objects, ahead of newlib, which needs them.
add_library(mdptrack_fwunit OBJECT src/runner.cpp src/main.cpp src/syscalls.cpp)
target_include_directories(mdptrack_fwunit PUBLIC include)
target_link_libraries(mdptrack_fwunit PRIVATE mdptrack_platform mdptrack_embedded
  mdptrack_warnings)
# Every board's RAM region starts at 0x20000000 (linker/*.ld); the heap may use all of it
# above .bss (the stacks sit at its bottom).
math(EXPR mdptrack_fwunit_ram_end "0x20000000 + ${MDPTRACK_RAM_BYTES}" OUTPUT_FORMAT HEXADECIMAL)
target_link_options(mdptrack_fwunit INTERFACE
  -Wl,--defsym=mdptrack_fwunit_heap_end=${mdptrack_fwunit_ram_end}
  -u _printf_float)
target_link_libraries(mdptrack_fwunit INTERFACE m)

# mdptrack_add_unit_firmware(<unit> SOURCES <files...> [LIBS <targets...>] [TIMEOUT <s>])
# Builds bin/fw_unit_<unit>.elf (16 KB thread stack) and registers CTest test fw.unit.<unit>.
# The sample sizes are the host's: every image runs in seconds in QEMU (README.md), so there
# is no firmware-only reduction. TIMEOUT (default 30 s) is several times the measured time.
function(mdptrack_add_unit_firmware unit)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 30)
  endif()
  mdptrack_add_firmware(fw_unit_${unit} SOURCES ${ARG_SOURCES}
    LIBS mdptrack_fwunit ${ARG_LIBS} mdptrack STACK_SIZE 16384)
  mdptrack_add_qemu_test(NAME fw.unit.${unit} ELF fw_unit_${unit} TIMEOUT ${ARG_TIMEOUT})
endfunction()

# fixed: ~10 s in QEMU on f405 alone (1.6 M checks on 200k-sample loops, soft-float double
# refs), but 51-54 s measured with the whole CI running beside it on two cores: 180 s.
mdptrack_add_unit_firmware(fixed SOURCES ${MDPTRACK_HOST_TESTS_DIR}/fixed/fixed_test.cpp
  TIMEOUT 180)
mdptrack_add_unit_firmware(model SOURCES ${MDPTRACK_HOST_TESTS_DIR}/model/model_params_test.cpp)
mdptrack_add_unit_firmware(frame SOURCES ${MDPTRACK_HOST_TESTS_DIR}/frame/frame_test.cpp)
mdptrack_add_unit_firmware(estimate SOURCES ${MDPTRACK_HOST_TESTS_DIR}/estimate/estimate_test.cpp
  ${MDPTRACK_HOST_TESTS_DIR}/estimate/motion_test.cpp)
mdptrack_add_unit_firmware(table
  SOURCES ${MDPTRACK_HOST_TESTS_DIR}/table/crc32_test.cpp
    ${MDPTRACK_HOST_TESTS_DIR}/table/table1_test.cpp
  LIBS mdptrack_table1)
# The tracker tests run on the committed Table I (src/tracker_table1.cpp provides Shared()).
# The C ABI tests are an image of their own: both sets' buffers do not fit 128 KB together.
mdptrack_add_unit_firmware(tracker
  SOURCES ${MDPTRACK_HOST_TESTS_DIR}/tracker/command_test.cpp
    ${MDPTRACK_HOST_TESTS_DIR}/tracker/tracker_test.cpp
    ${MDPTRACK_HOST_TESTS_DIR}/tracker/version_test.cpp src/tracker_table1.cpp
  LIBS mdptrack_table1)
target_compile_definitions(fw_unit_tracker PRIVATE MDPTRACK_PROJECT_VERSION="${PROJECT_VERSION}")
mdptrack_add_unit_firmware(tracker_capi
  SOURCES ${MDPTRACK_HOST_TESTS_DIR}/tracker/tracker_capi_test.cpp src/tracker_table1.cpp
  LIBS mdptrack_table1)
# The refine tests run on the committed Table I too (src/refine_table1.cpp: TestCoarse()),
# including the committed f405 benchmark cases of firmware/apps/bench/generated.
mdptrack_add_unit_firmware(refine
  SOURCES ${MDPTRACK_HOST_TESTS_DIR}/refine/refine_test.cpp src/refine_table1.cpp
  LIBS mdptrack_table1)
target_include_directories(fw_unit_refine PRIVATE ${MDPTRACK_HOST_TESTS_DIR}/refine
  ${PROJECT_SOURCE_DIR}/firmware/apps/bench/generated)
foreach(image fw_unit_tracker fw_unit_tracker_capi)
  target_include_directories(${image} PRIVATE ${MDPTRACK_HOST_TESTS_DIR}/tracker)
endforeach()

# The canary: must fail (exit status 1), and its report must name what failed.
mdptrack_add_firmware(fw_unit_canary SOURCES canary/canary_test.cpp LIBS mdptrack_fwunit)
mdptrack_add_qemu_test(NAME fw.unit.canary ELF fw_unit_canary WILL_FAIL TIMEOUT 20)
mdptrack_add_qemu_test(NAME fw.unit.canary_report ELF fw_unit_canary TIMEOUT 20)
# Passes on the output alone (the exit status is checked by fw.unit.canary): both failure
# lines with expression and values, and the summary; fails if the test body went on after
# its failed CHECK.
set_tests_properties(fw.unit.canary_report PROPERTIES
  PASS_REGULAR_EXPRESSION
    "canary_test.cpp:[0-9]+: FAILED CHECK\\(two \\+ 2 == 5\\).*canary_test.cpp:[0-9]+: FAILED LONGS_EQUAL\\(5, two \\+ 2\\) expected 5 but was 4.*unit: 3 tests, 2 failures, 3 checks"
  FAIL_REGULAR_EXPRESSION "still running after a failed check")

# The C ABI image runs the float boundary (mdptrack_tracker_update_f), whose arguments are
# passed in core or VFP registers by the float ABI: part of the f405-soft subset.
set_tests_properties(fw.unit.tracker_capi PROPERTIES LABELS "firmware;qemu;float_abi")
