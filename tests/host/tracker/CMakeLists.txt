mdptrack_add_host_test(version SOURCES version_test.cpp)
