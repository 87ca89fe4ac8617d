# An integrator's project that builds mdptrack from source: add_subdirectory of lib/ and
# tables/ (the committed Table I set), then the same C ABI check as the installed consumer.
cmake_minimum_required(VERSION 3.25)
project(mdptrack_subdir_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(MDPTRACK_SOURCE "" CACHE PATH "mdptrack source tree")
add_subdirectory(${MDPTRACK_SOURCE}/lib mdptrack)
add_subdirectory(${MDPTRACK_SOURCE}/tables mdptrack_tables)
add_executable(consumer ${CMAKE_CURRENT_SOURCE_DIR}/../consumer/main.c)
set_target_properties(consumer PROPERTIES LINKER_LANGUAGE CXX)
target_link_libraries(consumer PRIVATE mdptrack_table1 mdptrack)
