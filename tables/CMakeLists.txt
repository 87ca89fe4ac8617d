# tables/: configs (Table I and others) and the committed generated table sets.
# Each generated C++ table <stem> becomes `mdptrack_<stem>` (alias and installed name
# mdptrack::<stem>), linked by firmware and host tests: the blob in section .tables, the C
# accessors of include/mdptrack/tables/<stem>.h, and for C++ the generated <stem>.hpp (source
# tree only). The sets:
#   table1      the paper's Table I model, target speeds 0..12 m/s
#   table_wind  the default set: Table I's model to 20 m/s (the airspeed + 8 m/s), for the
#               target's speed relative to the air mass in wind
# Regenerate them with `mdptrack solve` + `mdptrack pack` (see lib/table/README.md); the tests
# host.pack_regenerate_<stem> check that the committed files are what the configs give.
set(MDPTRACK_TABLE1_CONFIG ${CMAKE_CURRENT_SOURCE_DIR}/configs/table1.json CACHE INTERNAL "")
set(MDPTRACK_TABLE_STEMS table1 table_wind CACHE INTERNAL "")
if(NOT TARGET mdptrack_embedded)
  include(${CMAKE_CURRENT_LIST_DIR}/../cmake/MdptrackFlags.cmake)
endif()
foreach(stem IN LISTS MDPTRACK_TABLE_STEMS)
  # The table sets are part of the source: without one the build stops here, rather than
  # leaving out every test, bench and image that needs it.
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/generated/${stem}.cpp)
    message(FATAL_ERROR "tables/generated/${stem}.cpp is missing: regenerate it with `mdptrack "
      "solve` and `mdptrack pack` (lib/table/README.md, \"Regenerating the committed sets\")")
  endif()
  add_library(mdptrack_${stem} STATIC generated/${stem}.cpp src/${stem}_c.cpp)
  add_library(mdptrack::${stem} ALIAS mdptrack_${stem})
  set_target_properties(mdptrack_${stem} PROPERTIES EXPORT_NAME ${stem})
  target_include_directories(mdptrack_${stem} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/generated>
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
  target_link_libraries(mdptrack_${stem} PUBLIC mdptrack
    PRIVATE $<BUILD_INTERFACE:mdptrack_embedded>)
endforeach()

# Installed beside lib/ by mdptrack's own build (find_package(mdptrack) gives mdptrack::table1).
if(NOT PROJECT_NAME STREQUAL "mdptrack")
  return()
endif()
include(GNUInstallDirs)
foreach(stem IN LISTS MDPTRACK_TABLE_STEMS)
  install(TARGETS mdptrack_${stem} EXPORT mdptrackTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(FILES include/mdptrack/tables/${stem}.h DESTINATION include/mdptrack/tables)
endforeach()
