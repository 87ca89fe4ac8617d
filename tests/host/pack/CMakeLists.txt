mdptrack_add_host_test(pack SOURCES generated_cpp_test.cpp committed_table_test.cpp
  serve_check_test.cpp
  LIBS mdptrack_tools mdptrack_table1)
target_compile_definitions(pack_test PRIVATE
  MDPTRACK_TABLE1_BIN="${PROJECT_SOURCE_DIR}/tables/generated/table1.bin")

# Regenerates the committed Table I set from its config (solve + pack) and compares it byte for
# byte. The solve takes ~7 s optimised; under ASan it is several times slower, so the test is
# registered in non-sanitizer builds only.
if(NOT MDPTRACK_SANITIZE)
  add_test(NAME host.pack_regenerate_table1
    COMMAND ${CMAKE_COMMAND}
      -DMDPTRACK=$<TARGET_FILE:mdptrack_cli>
      -DCONFIG=${PROJECT_SOURCE_DIR}/tables/configs/table1.json
      -DGENERATED=${PROJECT_SOURCE_DIR}/tables/generated
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/regenerate
      -P ${CMAKE_CURRENT_SOURCE_DIR}/regenerate_table1.cmake)
  set_tests_properties(host.pack_regenerate_table1 PROPERTIES TIMEOUT 300)
endif()
