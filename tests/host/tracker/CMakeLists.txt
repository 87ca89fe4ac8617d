mdptrack_add_host_test(version SOURCES version_test.cpp)
mdptrack_add_host_test(tracker SOURCES tracker_test.cpp LIBS mdptrack_tools)
