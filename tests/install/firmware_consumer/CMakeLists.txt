# An integrator's firmware project: finds an installed mdptrack (a firmware preset's
# `cmake --install`), links the C app with the Table I set and the QEMU test platform, and
# runs it in QEMU with the installed mdptrack_add_qemu_test (ctest in this build).
cmake_minimum_required(VERSION 3.25)
project(mdptrack_firmware_consumer LANGUAGES C CXX)
find_package(mdptrack 0.2 REQUIRED CONFIG)
set(app ${CMAKE_CURRENT_SOURCE_DIR}/../c_app)
add_executable(c_app ${app}/main.c ${app}/guidance.c ${app}/console_qemu.c)
# lib/ is C++ (freestanding, no runtime): link through the C++ driver.
set_target_properties(c_app PROPERTIES SUFFIX ".elf" LINKER_LANGUAGE CXX)
# mdptrack::qemu_testing brings the startup and the board's linker script.
target_link_libraries(c_app PRIVATE mdptrack::table1 mdptrack::qemu_testing)
target_link_options(c_app PRIVATE -Wl,--defsym=mdptrack_stack_size=4096)
enable_testing()
mdptrack_add_qemu_test(NAME c_app ELF c_app EXPECT ${app}/c_app_expect.txt)
