# An integrator's firmware project that builds mdptrack from source: add_subdirectory of
# lib/, tables/ and firmware/platform/, the board table and QEMU helpers from cmake/, then the
# same C app and QEMU check as the installed consumer.
cmake_minimum_required(VERSION 3.25)
project(mdptrack_firmware_subdir_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(MDPTRACK_SOURCE "" CACHE PATH "mdptrack source tree")
list(APPEND CMAKE_MODULE_PATH ${MDPTRACK_SOURCE}/cmake)
include(MdptrackQemu)  # board table (MDPTRACK_LINKER_SCRIPT, ...) and mdptrack_add_qemu_test
add_subdirectory(${MDPTRACK_SOURCE}/lib mdptrack)
add_subdirectory(${MDPTRACK_SOURCE}/tables mdptrack_tables)
add_subdirectory(${MDPTRACK_SOURCE}/firmware/platform mdptrack_platform)
set(app ${CMAKE_CURRENT_SOURCE_DIR}/../c_app)
add_executable(c_app ${app}/main.c ${app}/guidance.c ${app}/console_qemu.c)
set_target_properties(c_app PROPERTIES SUFFIX ".elf" LINKER_LANGUAGE CXX)
target_link_libraries(c_app PRIVATE mdptrack::table1 mdptrack::qemu_testing)
target_link_options(c_app PRIVATE -L${MDPTRACK_LINKER_DIR} -T${MDPTRACK_LINKER_SCRIPT}
  -Wl,--defsym=mdptrack_stack_size=4096)
enable_testing()
mdptrack_add_qemu_test(NAME c_app ELF c_app EXPECT ${app}/c_app_expect.txt)
