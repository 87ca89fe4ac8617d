# The include-layer gate (tests/check_layers): the source tree has no upward include, and the
# gate fails on each canary tree, one crossing apiece: lib/ including the firmware platform,
# host_tools/ including firmware/, firmware/ including host_tools/, lib/ naming a host
# library's header, and an include the gate cannot resolve (a macro).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME host.layers
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/check_layers --root ${PROJECT_SOURCE_DIR})
set_tests_properties(host.layers PROPERTIES TIMEOUT 60 LABELS gate)
foreach(canary lib_firmware host_firmware firmware_host lib_system macro_include)
  add_test(NAME host.layers_canary_${canary}
    COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/check_layers
      --root ${CMAKE_CURRENT_SOURCE_DIR}/canary_${canary})
  set_tests_properties(host.layers_canary_${canary} PROPERTIES WILL_FAIL TRUE TIMEOUT 60
    LABELS gate)
endforeach()
