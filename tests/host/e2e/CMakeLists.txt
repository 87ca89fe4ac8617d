# End-to-end tests of the guide firmware and the host side of its golden data (the
# generators are in host_tools/gen, the freshness of their files is tested in tests/host/gen).
#   host.e2e           (groups not named E2e*) protocol parser (the firmware's, built for the
#                      host), the committed golden decisions against the committed table,
#                      freshness of tests/firmware/guide/paper_requests.txt (the guide
#                      bench's input: the online closed loop's lines), process controller;
#                      no QEMU
#   host.e2e_qemu      the paper's scenarios closed loop through the guide firmware in QEMU
#                      vs the host-built lib/ Tracker; SKIPPED (exit 77) when the f405 guide
#                      ELF is missing (MDPTRACK_GUIDE_ELF, default build/f405/bin/guide.elf)
#                      or, for the default, older than this build's lib/ (stale).
#                      The f405 build runs the same binary on its own fresh ELF (fw.e2e).
set(guide_fw_dir ${PROJECT_SOURCE_DIR}/firmware/apps/guide)
# As mdptrack_add_host_test, but registered twice with CppUTest group filters.
add_executable(e2e_test protocol_fw_test.cpp golden_test.cpp process_controller_test.cpp
  e2e_qemu_test.cpp protocol_tracker_controller.cpp
  paper_requests_test.cpp utm_positions_test.cpp utm_stream.cpp ${MDPTRACK_SIM_FIXTURES} ${guide_fw_dir}/guide_protocol.cpp
  ${guide_fw_dir}/guide_selftest.cpp ${PROJECT_SOURCE_DIR}/host_tools/sim/process_controller.cpp)
target_link_libraries(e2e_test PRIVATE mdptrack_test_main mdptrack mdptrack_warnings
  mdptrack_tools mdptrack_table1 mdptrack_table_wind)
add_test(NAME host.e2e COMMAND e2e_test -v -xg E2e)
target_include_directories(e2e_test PRIVATE ${guide_fw_dir} ${guide_fw_dir}/generated
  ${CMAKE_CURRENT_SOURCE_DIR})
find_program(MDPTRACK_QEMU_FOR_E2E qemu-system-arm)
target_compile_definitions(e2e_test PRIVATE
  MDPTRACK_DEFAULT_GUIDE_ELF="${PROJECT_SOURCE_DIR}/build/f405/bin/guide.elf"
  MDPTRACK_HOST_LIB="$<TARGET_FILE:mdptrack>"
  MDPTRACK_QEMU_PATH="${MDPTRACK_QEMU_FOR_E2E}"
  MDPTRACK_E2E_RECORD_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  MDPTRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MDPTRACK_CLI_PATH="$<TARGET_FILE:mdptrack_cli>")
# The host `mdptrack guide` against the firmware, byte for byte.
add_dependencies(e2e_test mdptrack_cli)
add_test(NAME host.e2e_qemu COMMAND e2e_test -v -g E2eQemu)
set_tests_properties(host.e2e_qemu PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
# The 1% RMSE criterion: lib/ lookup vs the simulator's double lookup, the Tracker's double
# twin (host_tools/reference/tracker_reference.hpp).
add_test(NAME host.e2e_reference COMMAND e2e_test -v -g E2eReference)
set_tests_properties(host.e2e_reference PROPERTIES TIMEOUT 300)
