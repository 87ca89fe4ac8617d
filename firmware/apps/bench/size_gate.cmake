# cmake -P script: flash and RAM gates of a firmware image from its linker symbols.
#   -DNM=arm-none-eabi-nm -DELF=... -DFLASH_BUDGET=bytes -DRAM_BUDGET=bytes
# Prints image_flash_bytes (code + rodata + .tables + .data image, from the vector table to
# mdptrack_flash_end) and image_ram_bytes (.data + .bss) and fails when either is over.
execute_process(COMMAND ${NM} ${ELF} OUTPUT_VARIABLE syms RESULT_VARIABLE rc)
if(NOT rc STREQUAL "0")
  message(FATAL_ERROR "size_gate: ${NM} failed on ${ELF}")
endif()
foreach(sym mdptrack_vector_table mdptrack_flash_end mdptrack_data_start mdptrack_bss_end)
  if(NOT syms MATCHES "([0-9a-f]+) [A-Za-z] ${sym}\n")
    message(FATAL_ERROR "size_gate: symbol ${sym} missing in ${ELF}")
  endif()
  math(EXPR ${sym} "0x${CMAKE_MATCH_1}")
endforeach()
math(EXPR flash "${mdptrack_flash_end} - ${mdptrack_vector_table}")
math(EXPR ram "${mdptrack_bss_end} - ${mdptrack_data_start}")
message("image_flash_bytes: ${flash}")
message("image_ram_bytes: ${ram}")
if(flash GREATER FLASH_BUDGET)
  message(FATAL_ERROR "size_gate: image_flash_bytes ${flash} over the budget ${FLASH_BUDGET}")
endif()
if(ram GREATER RAM_BUDGET)
  message(FATAL_ERROR "size_gate: image_ram_bytes ${ram} over the budget ${RAM_BUDGET}")
endif()
