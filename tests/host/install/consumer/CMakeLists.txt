# An integrator's project: finds an installed mdptrack and links its C ABI.
cmake_minimum_required(VERSION 3.25)
project(mdptrack_consumer LANGUAGES C CXX)
find_package(mdptrack 0.2 REQUIRED CONFIG)
add_executable(consumer main.c)
# lib/ is C++: link through the C++ driver.
set_target_properties(consumer PROPERTIES LINKER_LANGUAGE CXX)
target_link_libraries(consumer PRIVATE mdptrack::mdptrack)
