# mdptrack_platform (alias and installed name mdptrack::qemu_testing): the platform seam for
# Cortex-M under QEMU (see ../README.md): startup, faults, semihosting console, instruction
# counter, stack painting, and the C seam qemu_testing.h.
add_library(mdptrack_platform STATIC
  src/startup.cpp
  src/faults.cpp
  src/console.cpp
  src/insn_counter.cpp
  src/stack_paint.cpp
  src/qemu_testing.cpp)
add_library(mdptrack::qemu_testing ALIAS mdptrack_platform)
set_target_properties(mdptrack_platform PROPERTIES EXPORT_NAME qemu_testing)
target_include_directories(mdptrack_platform PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_compile_features(mdptrack_platform PUBLIC cxx_std_20)
target_compile_definitions(mdptrack_platform PRIVATE
  MDPTRACK_SYSTICK_HZ=${MDPTRACK_SYSTICK_HZ}
  MDPTRACK_ICOUNT_SHIFT=${MDPTRACK_ICOUNT_SHIFT})
target_link_libraries(mdptrack_platform PRIVATE
  $<BUILD_INTERFACE:mdptrack_warnings> $<BUILD_INTERFACE:mdptrack_embedded>)

# Installed, an image that links mdptrack::qemu_testing is linked with the board's script (the
# in-tree mdptrack_add_firmware passes it itself) and without the C library's startup files.
get_filename_component(board_script ${MDPTRACK_LINKER_SCRIPT} NAME)
set(installed_linker_dir "$<INSTALL_PREFIX>/${CMAKE_INSTALL_LIBDIR}/cmake/mdptrack/linker")
target_link_options(mdptrack_platform INTERFACE
  "$<INSTALL_INTERFACE:-L${installed_linker_dir}>"
  "$<INSTALL_INTERFACE:-T${installed_linker_dir}/${board_script}>"
  "$<INSTALL_INTERFACE:-nostartfiles>"
  "$<INSTALL_INTERFACE:-Wl,--gc-sections>")
if(PROJECT_NAME STREQUAL "mdptrack")
  install(TARGETS mdptrack_platform EXPORT mdptrackTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION include)
endif()
