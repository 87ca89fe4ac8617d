# crc32_test.cpp and table1_test.cpp are portable (also firmware tests: tests/firmware/unit);
# policy_table_test.cpp and corruption_test.cpp (tables made by host_tools/pack) and
# after_load_test.cpp (exact-size heap copies, for ASan) are host-only.
mdptrack_add_host_test(table
  SOURCES crc32_test.cpp table1_test.cpp policy_table_test.cpp corruption_test.cpp
    after_load_test.cpp
  LIBS mdptrack_tools mdptrack_table1)
