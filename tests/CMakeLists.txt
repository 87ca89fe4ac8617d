# tests/: host tests (CppUTest), fuzzers, and firmware tests in QEMU, all under CTest.
if(MDPTRACK_FIRMWARE)
  add_subdirectory(firmware)
else()
  add_subdirectory(host)
  # The fuzzers are their own clang build with ASan and UBSan whatever the preset: run once, in
  # the plain host preset.
  if(NOT MDPTRACK_SANITIZE)
    add_subdirectory(fuzz)
  endif()
  if(MDPTRACK_COVERAGE)
    add_subdirectory(coverage)
  endif()
endif()
add_subdirectory(install)  # the integrator's routes: the C app, installed and from source

# The docs' figures (tests/check_figures): every `<!--fig PRESET/BENCH KEY-->` marker of this
# preset must equal what its benchmark prints now. MDPTRACK_PRESET is set by CMakePresets.json.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
set(check_figures ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_figures)
if(MDPTRACK_PRESET MATCHES "^(host|f405|f405-soft|m3|m7)$")
  add_test(NAME docs.figures
    COMMAND ${check_figures} --preset ${MDPTRACK_PRESET} --build-dir ${CMAKE_BINARY_DIR})
  # The benches run under QEMU -icount or replay the paper's paths: minutes, not seconds.
  # f405-soft's figures are its worst update, which the float ABI's calling convention can
  # change: they belong to the preset's float_abi subset.
  set(figure_labels docs)
  if(MDPTRACK_PRESET STREQUAL "f405-soft")
    set(figure_labels "docs;float_abi")
  endif()
  set_tests_properties(docs.figures PROPERTIES TIMEOUT 1800 RUN_SERIAL TRUE
    LABELS "${figure_labels}")
endif()
if(MDPTRACK_PRESET STREQUAL "host")
  # Code examples in the docs are copies of tested files (tests/check_examples); the canary
  # is a stale copy, which must fail.
  add_test(NAME docs.examples COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_examples)
  add_test(NAME docs.examples_canary COMMAND ${Python3_EXECUTABLE}
    ${CMAKE_CURRENT_SOURCE_DIR}/check_examples --docs ${CMAKE_CURRENT_SOURCE_DIR}/examples/canary_stale.txt)
  set_tests_properties(docs.examples_canary PROPERTIES WILL_FAIL TRUE)
  set_tests_properties(docs.examples docs.examples_canary PROPERTIES TIMEOUT 60 LABELS docs)
  add_test(NAME docs.figures_lint COMMAND ${check_figures} --lint)
  # The check can fail: a figure that disagrees with its bench, and one the bench does not
  # print, must each fail; the same figure written right must pass.
  set(canary ${CMAKE_CURRENT_SOURCE_DIR}/figures)
  foreach(case right wrong missing)
    add_test(NAME docs.figures_canary_${case}
      COMMAND ${check_figures} --preset host --build-dir ${CMAKE_BINARY_DIR}
        --docs ${canary}/canary_${case}.txt)
  endforeach()
  set_tests_properties(docs.figures_canary_wrong docs.figures_canary_missing PROPERTIES
    WILL_FAIL TRUE)
  set_tests_properties(docs.figures_lint docs.figures_canary_right docs.figures_canary_wrong
    docs.figures_canary_missing PROPERTIES TIMEOUT 120 LABELS docs)
endif()
