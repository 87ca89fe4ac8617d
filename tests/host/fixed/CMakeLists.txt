mdptrack_add_host_test(fixed SOURCES fixed_test.cpp)
