# Firmware images. Each folder builds its ELFs with mdptrack_add_firmware().
add_subdirectory(selftest)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/guide/CMakeLists.txt)
  add_subdirectory(guide)
endif()
add_subdirectory(bench)
