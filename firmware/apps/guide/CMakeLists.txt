# The guide firmware (issue 8): the `mdptrack guide` protocol over the semihosting console,
# the whole tracker (lib/) and the committed Table I set in flash, with a boot self-test.
#   guide.elf          online controller (the Tracker's default)
#   guide_lookup.elf   lookup controller
#   guide_bench.elf    the same code path measured: budgets as `key: value` (see guide_bench.cpp)
#   guide_fault_*.elf  fault injection for the tests (truncated table, wrong golden decision)
# Tests (fw.guide.*) and gates are registered in tests/firmware/guide/.
set(guide_common guide_protocol.cpp guide_selftest.cpp)
mdptrack_add_firmware(guide SOURCES guide_main.cpp ${guide_common}
  LIBS mdptrack_table1 mdptrack)
mdptrack_add_firmware(guide_lookup SOURCES guide_main.cpp ${guide_common}
  LIBS mdptrack_table1 mdptrack)
target_compile_definitions(guide_lookup PRIVATE MDPTRACK_GUIDE_LOOKUP)
foreach(fault 1 2)
  mdptrack_add_firmware(guide_fault_${fault} SOURCES guide_main.cpp ${guide_common}
    LIBS mdptrack_table1 mdptrack)
  target_compile_definitions(guide_fault_${fault} PRIVATE MDPTRACK_GUIDE_INJECT_FAULT=${fault})
endforeach()
mdptrack_add_firmware(guide_bench SOURCES guide_bench.cpp ${guide_common}
  LIBS mdptrack_table1 mdptrack)
target_compile_definitions(guide_bench PRIVATE
  MDPTRACK_GUIDE_FLASH_BUDGET_BYTES=131072 MDPTRACK_GUIDE_RAM_BUDGET_BYTES=65536)

# `--target bench`: lib/'s share of the guide image (lib_flash_bytes, lib_ram_bytes, ...).
mdptrack_add_bench(lib_footprint
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lib_footprint.sh $<TARGET_FILE:guide>
  DEPENDS guide)
