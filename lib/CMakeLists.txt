# lib/: the freestanding guidance library that gets flashed (see lib/README.md).
# One static library, `mdptrack` (alias mdptrack::mdptrack), built from one folder per module.
# Each module folder adds its sources with target_sources(mdptrack PRIVATE ...) and keeps its
# public headers under <module>/include/mdptrack/<module>/.
# Dependencies point down this list: fixed <- model <- table, frame, estimate <- refine <- tracker.
set(MDPTRACK_LIB_MODULES fixed model table frame estimate refine tracker)

# Used on its own (an integrator's add_subdirectory(path/to/mdptrack/lib)), lib/ brings its
# own compile policy; in mdptrack's build the top level has defined it already.
if(NOT TARGET mdptrack_embedded)
  include(${CMAKE_CURRENT_LIST_DIR}/../cmake/MdptrackFlags.cmake)
endif()

add_library(mdptrack STATIC)
add_library(mdptrack::mdptrack ALIAS mdptrack)
target_compile_features(mdptrack PUBLIC cxx_std_20)
target_link_libraries(mdptrack PRIVATE
  $<BUILD_INTERFACE:mdptrack_warnings> $<BUILD_INTERFACE:mdptrack_embedded>)
set_target_properties(mdptrack PROPERTIES EXPORT_NAME mdptrack)
# Coverage: unoptimised so that lines and branches map to the source; atomic counters because
# the simulator and the solver call lib/ from several threads (plain counters lose updates and
# gcov then derives negative branch counts); absolute source paths because ccache (with
# CCACHE_BASEDIR) compiles with relative ones, which gcov resolves from the wrong folder.
if(MDPTRACK_COVERAGE)
  target_compile_options(mdptrack PRIVATE --coverage -O0 -fprofile-update=atomic
    -fprofile-abs-path)
endif()

foreach(module IN LISTS MDPTRACK_LIB_MODULES)
  add_subdirectory(${module})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/include)
    target_include_directories(mdptrack PUBLIC
      $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${module}/include>)
    install(DIRECTORY ${module}/include/ DESTINATION include)
  endif()
endforeach()
target_include_directories(mdptrack PUBLIC $<INSTALL_INTERFACE:include>)

# Install and package rules belong to mdptrack's own build (find_package(mdptrack) after
# cmake --install); an integrator's add_subdirectory build does not install us.
if(NOT PROJECT_NAME STREQUAL "mdptrack")
  return()
endif()
include(GNUInstallDirs)
install(TARGETS mdptrack EXPORT mdptrackTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT mdptrackTargets NAMESPACE mdptrack:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mdptrack)
include(CMakePackageConfigHelpers)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/../cmake/mdptrackConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/mdptrackConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mdptrack)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/mdptrackConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mdptrackConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/mdptrackConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mdptrack)
# Every build installs mdptrack_add_policy_table() (with the host package's bin/mdptrack it
# finds the tool by itself; a firmware project names it with MDPTRACK_TOOL).
set(cmake_dir ${CMAKE_CURRENT_LIST_DIR}/../cmake)
install(FILES ${cmake_dir}/MdptrackPolicyTable.cmake ${cmake_dir}/MdptrackPolicyTableRun.cmake
  ${cmake_dir}/MdptrackScriptArgs.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mdptrack)
# A firmware build also installs the linker scripts (the .tables fragment and the QEMU board
# scripts) and the QEMU test helpers the package config includes.
if(MDPTRACK_FIRMWARE)
  install(FILES ${cmake_dir}/MdptrackQemu.cmake ${cmake_dir}/MdptrackQemuRun.cmake
    ${cmake_dir}/MdptrackFirmware.cmake ${cmake_dir}/MdptrackNmGuard.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mdptrack)
  install(DIRECTORY ${CMAKE_CURRENT_LIST_DIR}/../linker/ DESTINATION
    ${CMAKE_INSTALL_LIBDIR}/cmake/mdptrack/linker FILES_MATCHING PATTERN "*.ld")
endif()
