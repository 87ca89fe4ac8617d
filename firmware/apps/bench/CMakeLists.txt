# Every MCU benchmark, and the figures taken from the firmware images. `cmake --build --preset
# <firmware preset> --target bench` runs them (with the other registered benches); each prints
# `key: value` lines.
#   platform_bench      the instruction counter's calibration
#   table_lookup_bench  lib/table: instructions per Action() and per Load (the default set)
#   refine_bench        lib/refine: both engines on the committed cases of generated/ (Table I), with
#                       agreement against the double reference and bit-exactness against the
#                       host (refine_stack_static, rollout_stack_static: -fstack-usage sums)
#   guide_bench         the guide firmware's code path on tests/firmware/guide/
#                       paper_requests.txt: flash, RAM, stack peak, instructions per update
#   lib_footprint       lib/'s share of guide.elf, from its map file
#   guide_size          guide.elf against the flash and RAM budgets (size_gate.cmake)
# generated/ holds only generated files (host_tools/gen; each first line gives the command).
mdptrack_add_firmware(platform_bench SOURCES platform_bench.cpp)
mdptrack_add_firmware_bench(platform ELF platform_bench)


mdptrack_add_firmware(table_lookup_bench SOURCES table_lookup_bench.cpp
  LIBS mdptrack_table_wind mdptrack)
mdptrack_add_firmware_bench(table_lookup ELF table_lookup_bench)

mdptrack_add_firmware(refine_bench SOURCES refine_bench.cpp LIBS mdptrack_table1 mdptrack)
target_include_directories(refine_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/generated)
mdptrack_add_firmware_bench(refine ELF refine_bench TIMEOUT 600)
# Static stack figures: -fstack-usage on lib/refine's sources (see lib/refine/CMakeLists.txt).
mdptrack_add_bench(refine_stack_static
  COMMAND ${CMAKE_COMMAND}
    -DSU=${CMAKE_BINARY_DIR}/lib/CMakeFiles/mdptrack.dir/refine/src/corridor.cpp.su
    -P ${CMAKE_CURRENT_SOURCE_DIR}/stack_usage.cmake
  DEPENDS mdptrack)
mdptrack_add_bench(rollout_stack_static
  COMMAND ${CMAKE_COMMAND}
    -DSU=${CMAKE_BINARY_DIR}/lib/CMakeFiles/mdptrack.dir/refine/src/rollout.cpp.su
    -DKEY=rollout_stack_bytes_static -P ${CMAKE_CURRENT_SOURCE_DIR}/stack_usage.cmake
  DEPENDS mdptrack)

# The guide firmware's code path measured (its protocol and self-test sources, its goldens).
set(guide_dir ${PROJECT_SOURCE_DIR}/firmware/apps/guide)
mdptrack_add_firmware(guide_bench
  SOURCES guide_bench.cpp ${guide_dir}/guide_protocol.cpp ${guide_dir}/guide_selftest.cpp
  LIBS mdptrack_table_wind mdptrack)
target_include_directories(guide_bench PRIVATE ${guide_dir} ${guide_dir}/generated)
target_compile_definitions(guide_bench PRIVATE
  MDPTRACK_GUIDE_FLASH_BUDGET_BYTES=131072 MDPTRACK_GUIDE_RAM_BUDGET_BYTES=65536
  MDPTRACK_CORE_CLOCK_MHZ=${MDPTRACK_CORE_CLOCK_MHZ})
mdptrack_add_firmware_bench(guide ELF guide_bench
  STDIN ${PROJECT_SOURCE_DIR}/tests/firmware/guide/paper_requests.txt TIMEOUT 600)

# lib/'s share of the guide image (lib_flash_bytes, lib_ram_bytes, ...).
mdptrack_add_bench(lib_footprint
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lib_footprint.sh $<TARGET_FILE:guide>
  DEPENDS guide)

# guide.elf's flash and static RAM against the budgets, from nm (size_gate.cmake; the same
# script is the gate gate.guide.size in tests/firmware/guide).
mdptrack_add_bench(guide_size
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DELF=$<TARGET_FILE:guide> -DFLASH_BUDGET=131072
    -DRAM_BUDGET=65536 -P ${CMAKE_CURRENT_SOURCE_DIR}/size_gate.cmake
  DEPENDS guide)
