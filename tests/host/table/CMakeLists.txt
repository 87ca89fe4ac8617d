# crc32_test.cpp and table1_test.cpp are portable (also firmware tests: tests/firmware/unit);
# policy_table_test.cpp and corruption_test.cpp (tables made by host_tools/pack) are host-only.
set(mdptrack_table_test_sources crc32_test.cpp policy_table_test.cpp corruption_test.cpp)
if(TARGET mdptrack_table1)
  list(APPEND mdptrack_table_test_sources table1_test.cpp)
endif()
mdptrack_add_host_test(table SOURCES ${mdptrack_table_test_sources} LIBS mdptrack_tools)
if(TARGET mdptrack_table1)
  target_link_libraries(table_test PRIVATE mdptrack_table1)
endif()
