mdptrack_add_host_test(pack SOURCES generated_cpp_test.cpp committed_table_test.cpp
  serve_check_test.cpp
  LIBS mdptrack_tools mdptrack_table1 mdptrack_table_wind)
target_compile_definitions(pack_test PRIVATE
  MDPTRACK_TABLE1_BIN="${PROJECT_SOURCE_DIR}/tables/generated/table1.bin"
  MDPTRACK_TABLE_WIND_BIN="${PROJECT_SOURCE_DIR}/tables/generated/table_wind.bin")

# Regenerates each committed set from its config (solve + pack) and compares it byte for byte.
# The solves take ~7 s (Table I) and ~10 s (table_wind) optimised; under ASan they are several
# times slower, so the tests are registered in non-sanitizer builds only.
if(NOT MDPTRACK_SANITIZE)
  foreach(stem IN LISTS MDPTRACK_TABLE_STEMS)
    add_test(NAME host.pack_regenerate_${stem}
      COMMAND ${CMAKE_COMMAND}
        -DMDPTRACK=$<TARGET_FILE:mdptrack_cli>
        -DSTEM=${stem}
        -DCONFIG=${PROJECT_SOURCE_DIR}/tables/configs/${stem}.json
        -DGENERATED=${PROJECT_SOURCE_DIR}/tables/generated
        -DWORK=${CMAKE_CURRENT_BINARY_DIR}/regenerate_${stem}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/regenerate_table.cmake)
    set_tests_properties(host.pack_regenerate_${stem} PROPERTIES TIMEOUT 300)
  endforeach()
endif()
