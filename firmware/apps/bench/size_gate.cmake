# cmake -P script: flash and RAM gates of a firmware image from its linker symbols.
#   -DNM=arm-none-eabi-nm -DELF=... -DFLASH_BUDGET=bytes -DRAM_BUDGET=bytes [-DPREFIX=<p>]
#   [-DFORBID=<regex>]
# Prints image_flash_bytes (code + rodata + .tables + .data image, from the vector table to
# mdptrack_flash_end) and image_ram_bytes (.data + .bss) and fails when either is over.
# With PREFIX (e.g. c_app_) the keys are <p>flash_bytes, <p>static_ram_bytes (.data + .bss),
# <p>stack_reserved_bytes (thread stack with its guard + exception stack) and <p>ram_bytes,
# the sum of the two, which RAM_BUDGET then gates: all the RAM the image takes.
# With FORBID, a symbol name (as nm prints it, mangled) matching the regex fails the gate: code
# the image must not link (e.g. an engine its controller never runs).
execute_process(COMMAND ${NM} ${ELF} OUTPUT_VARIABLE syms RESULT_VARIABLE rc)
if(NOT rc STREQUAL "0")
  message(FATAL_ERROR "size_gate: ${NM} failed on ${ELF}")
endif()
foreach(sym mdptrack_vector_table mdptrack_flash_end mdptrack_data_start mdptrack_bss_end
    mdptrack_stack_bottom mdptrack_handler_stack_top)
  if(NOT syms MATCHES "([0-9a-f]+) [A-Za-z] ${sym}\n")
    message(FATAL_ERROR "size_gate: symbol ${sym} missing in ${ELF}")
  endif()
  math(EXPR ${sym} "0x${CMAKE_MATCH_1}")
endforeach()
math(EXPR flash "${mdptrack_flash_end} - ${mdptrack_vector_table}")
math(EXPR ram "${mdptrack_bss_end} - ${mdptrack_data_start}")
if(DEFINED PREFIX)
  math(EXPR stacks "${mdptrack_handler_stack_top} - ${mdptrack_stack_bottom}")
  message("${PREFIX}flash_bytes: ${flash}")
  message("${PREFIX}static_ram_bytes: ${ram}")
  message("${PREFIX}stack_reserved_bytes: ${stacks}")
  math(EXPR ram "${ram} + ${stacks}")
  set(flash_key ${PREFIX}flash_bytes)
  set(ram_key ${PREFIX}ram_bytes)
else()
  set(flash_key image_flash_bytes)
  set(ram_key image_ram_bytes)
  message("image_flash_bytes: ${flash}")
endif()
message("${ram_key}: ${ram}")
if(DEFINED FORBID)
  string(REGEX MATCHALL "[^\n]*${FORBID}[^\n]*" forbidden "${syms}")
  if(forbidden)
    list(LENGTH forbidden forbidden_count)
    list(GET forbidden 0 first_forbidden)
    message(FATAL_ERROR "size_gate: ${forbidden_count} symbols matching ${FORBID} in ${ELF}, "
      "e.g. ${first_forbidden}")
  endif()
endif()
if(flash GREATER FLASH_BUDGET)
  message(FATAL_ERROR "size_gate: ${flash_key} ${flash} over the budget ${FLASH_BUDGET}")
endif()
if(ram GREATER RAM_BUDGET)
  message(FATAL_ERROR "size_gate: ${ram_key} ${ram} over the budget ${RAM_BUDGET}")
endif()
