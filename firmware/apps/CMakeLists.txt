# Firmware images. Each folder builds its ELFs with mdptrack_add_firmware().
add_subdirectory(selftest)
add_subdirectory(bench)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/refine_bench/CMakeLists.txt)
  add_subdirectory(refine_bench)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/guide/CMakeLists.txt)
  add_subdirectory(guide)
endif()
