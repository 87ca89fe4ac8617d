# The include-layer gate (tests/check_layers): the source tree has no upward include, and the
# gate fails on canary/, a tree whose lib/ includes the firmware platform.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME host.layers
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/check_layers --root ${PROJECT_SOURCE_DIR})
add_test(NAME host.layers_canary
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/check_layers
    --root ${CMAKE_CURRENT_SOURCE_DIR}/canary)
set_tests_properties(host.layers_canary PROPERTIES WILL_FAIL TRUE)
set_tests_properties(host.layers host.layers_canary PROPERTIES TIMEOUT 60 LABELS gate)
