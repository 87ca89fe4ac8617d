# mdptrack: MDP-based guidance for a fixed-wing UAV tracking a moving ground target.
# One source tree, two kinds of build:
#   host presets (host, host-asan): lib/ for the host, host_tools/, CppUTest host tests;
#   firmware presets (f405, m3, m7): lib/ and firmware/ for Cortex-M, QEMU tests.
cmake_minimum_required(VERSION 3.25)
project(mdptrack VERSION 0.2.0 LANGUAGES C CXX ASM)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Every executable of a preset lands in build/<preset>/bin.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(MdptrackFlags)
include(MdptrackBench)
include(MdptrackPolicyTable)

if(CMAKE_CROSSCOMPILING)
  set(MDPTRACK_FIRMWARE ON)
else()
  set(MDPTRACK_FIRMWARE OFF)
endif()

enable_testing()

add_subdirectory(lib)
add_subdirectory(tables)
if(MDPTRACK_FIRMWARE)
  include(MdptrackQemu)
  add_subdirectory(firmware)
else()
  add_subdirectory(host_tools)
endif()
add_subdirectory(tests)
