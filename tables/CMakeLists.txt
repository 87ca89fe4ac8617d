# tables/: configs (Table I and others) and the committed generated table set.
# The generated C++ table becomes `mdptrack_table1`, linked by firmware and host tests.
# Regenerate it with `mdptrack solve` + `mdptrack pack` (see lib/table/README.md); the test
# host.pack_regenerate_table1 checks that the committed files are what the config gives.
set(MDPTRACK_TABLE1_CONFIG ${CMAKE_CURRENT_SOURCE_DIR}/configs/table1.json CACHE INTERNAL "")
# The table set is part of the source: without it the build stops here, rather than leaving
# out every test, bench and image that needs it.
if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/generated/table1.cpp)
  message(FATAL_ERROR "tables/generated/table1.cpp is missing: regenerate it with `mdptrack "
    "solve` and `mdptrack pack` (lib/table/README.md, \"Regenerating Table I\")")
endif()
add_library(mdptrack_table1 STATIC generated/table1.cpp)
target_include_directories(mdptrack_table1 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/generated)
target_link_libraries(mdptrack_table1 PUBLIC mdptrack PRIVATE mdptrack_embedded)
