mdptrack_add_host_test(table SOURCES crc32_test.cpp policy_table_test.cpp corruption_test.cpp
  LIBS mdptrack_tools)
