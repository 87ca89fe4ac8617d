# tables/: configs (Table I and others) and the committed generated table set.
# The generated C++ table becomes `mdptrack_table1` (alias and installed name
# mdptrack::table1), linked by firmware and host tests: the blob in section .tables, the C
# accessors of include/mdptrack/tables/table1.h, and for C++ the generated table1.hpp
# (source tree only). Regenerate it with `mdptrack solve` + `mdptrack pack` (see
# lib/table/README.md); the test host.pack_regenerate_table1 checks that the committed files
# are what the config gives.
set(MDPTRACK_TABLE1_CONFIG ${CMAKE_CURRENT_SOURCE_DIR}/configs/table1.json CACHE INTERNAL "")
# The table set is part of the source: without it the build stops here, rather than leaving
# out every test, bench and image that needs it.
if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/generated/table1.cpp)
  message(FATAL_ERROR "tables/generated/table1.cpp is missing: regenerate it with `mdptrack "
    "solve` and `mdptrack pack` (lib/table/README.md, \"Regenerating Table I\")")
endif()
if(NOT TARGET mdptrack_embedded)
  include(${CMAKE_CURRENT_LIST_DIR}/../cmake/MdptrackFlags.cmake)
endif()
add_library(mdptrack_table1 STATIC generated/table1.cpp src/table1_c.cpp)
add_library(mdptrack::table1 ALIAS mdptrack_table1)
set_target_properties(mdptrack_table1 PROPERTIES EXPORT_NAME table1)
target_include_directories(mdptrack_table1 PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/generated>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(mdptrack_table1 PUBLIC mdptrack
  PRIVATE $<BUILD_INTERFACE:mdptrack_embedded>)

# Installed beside lib/ by mdptrack's own build (find_package(mdptrack) gives mdptrack::table1).
if(NOT PROJECT_NAME STREQUAL "mdptrack")
  return()
endif()
include(GNUInstallDirs)
install(TARGETS mdptrack_table1 EXPORT mdptrackTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES include/mdptrack/tables/table1.h DESTINATION include/mdptrack/tables)
