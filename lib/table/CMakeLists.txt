target_sources(mdptrack PRIVATE src/crc32.cpp src/table_format.cpp src/policy_table.cpp src/table_scrub.cpp)
