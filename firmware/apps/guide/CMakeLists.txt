# The guide firmware: the `mdptrack guide` protocol over the semihosting console,
# the whole tracker (lib/) and the committed default set (table_wind) in flash, with a boot
# self-test.
#   guide.elf          online controller (the Tracker's default)
#   guide_lookup.elf   lookup controller
#   guide_fault_*.elf  fault injection for the tests (truncated table, wrong golden decision)
# Tests (fw.guide.*) and gates are registered in tests/firmware/guide/; the benchmark of this
# code path is firmware/apps/bench/guide_bench.cpp. generated/guide_golden.hpp is written by
# host_tools/gen/guide_golden_gen.
set(guide_common guide_protocol.cpp guide_selftest.cpp)
mdptrack_add_firmware(guide SOURCES guide_main.cpp ${guide_common}
  LIBS mdptrack_table_wind mdptrack)
mdptrack_add_firmware(guide_lookup SOURCES guide_main.cpp ${guide_common}
  LIBS mdptrack_table_wind mdptrack)
target_compile_definitions(guide_lookup PRIVATE MDPTRACK_GUIDE_LOOKUP)
foreach(fault 1 2)
  mdptrack_add_firmware(guide_fault_${fault} SOURCES guide_main.cpp ${guide_common}
    LIBS mdptrack_table_wind mdptrack)
  target_compile_definitions(guide_fault_${fault} PRIVATE MDPTRACK_GUIDE_INJECT_FAULT=${fault})
endforeach()
# The sensor's observation sigma is a build-time setting of the image (a flight controller
# flies one sensor): 0 (default) = unknown, the Tracker learns it from its 2.236 m prior; a
# value in [100, 100000] mm is the sensor's stated sigma (the config's obs_sigma_m * 1000).
set(MDPTRACK_GUIDE_OBS_SIGMA_MM 0 CACHE STRING
  "guide images: the sensor's stated observation sigma per axis, mm (0: learned)")
if(NOT MDPTRACK_GUIDE_OBS_SIGMA_MM MATCHES "^[0-9]+$" OR
   (NOT MDPTRACK_GUIDE_OBS_SIGMA_MM EQUAL 0 AND
    (MDPTRACK_GUIDE_OBS_SIGMA_MM LESS 100 OR MDPTRACK_GUIDE_OBS_SIGMA_MM GREATER 100000)))
  message(FATAL_ERROR "MDPTRACK_GUIDE_OBS_SIGMA_MM=${MDPTRACK_GUIDE_OBS_SIGMA_MM}: give 0 "
    "(learned) or a sigma in [100, 100000] mm")
endif()
foreach(image guide guide_lookup guide_fault_1 guide_fault_2)
  target_include_directories(${image} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
    ${CMAKE_CURRENT_SOURCE_DIR}/generated)
  target_compile_definitions(${image} PRIVATE
    MDPTRACK_GUIDE_OBS_SIGMA_MM=${MDPTRACK_GUIDE_OBS_SIGMA_MM})
endforeach()
