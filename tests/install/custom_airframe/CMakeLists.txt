# An integrator's firmware for another airframe (configs/fast_uav.json: 18 m/s, 80 m minimum
# turn radius, a fixed 60 degree camera, a 21 x 21 grid that solves in seconds): lib/ and the
# QEMU platform from source (add_subdirectory), the table from mdptrack_add_policy_table, which
# runs the host tool MDPTRACK_TOOL at build time. CONFIG picks another config (the failing
# build of configs/bad_airframe.json).
cmake_minimum_required(VERSION 3.25)
project(mdptrack_custom_airframe LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(MDPTRACK_SOURCE "" CACHE PATH "mdptrack source tree")
set(CONFIG ${CMAKE_CURRENT_SOURCE_DIR}/configs/fast_uav.json CACHE FILEPATH "model config")
list(APPEND CMAKE_MODULE_PATH ${MDPTRACK_SOURCE}/cmake)
include(MdptrackQemu)         # board table and mdptrack_add_qemu_test
include(MdptrackPolicyTable)  # mdptrack_add_policy_table
add_subdirectory(${MDPTRACK_SOURCE}/lib mdptrack)
add_subdirectory(${MDPTRACK_SOURCE}/firmware/platform mdptrack_platform)
add_executable(custom_airframe main.cpp)
set_target_properties(custom_airframe PROPERTIES SUFFIX ".elf")
target_compile_options(custom_airframe PRIVATE
  $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti -fno-threadsafe-statics>)
target_link_libraries(custom_airframe PRIVATE mdptrack::mdptrack mdptrack::qemu_testing)
target_link_options(custom_airframe PRIVATE -L${MDPTRACK_LINKER_DIR} -T${MDPTRACK_LINKER_SCRIPT})
mdptrack_add_policy_table(custom_airframe CONFIG ${CONFIG} NAME fast_uav)
enable_testing()
mdptrack_add_qemu_test(NAME custom_airframe ELF custom_airframe TIMEOUT 120)
