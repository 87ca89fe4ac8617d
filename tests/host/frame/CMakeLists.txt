mdptrack_add_host_test(frame SOURCES frame_test.cpp)
