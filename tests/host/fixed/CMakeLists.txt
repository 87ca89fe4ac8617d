# fixed_test.cpp is portable (also a firmware test: tests/firmware/unit); fixed_host_test.cpp
# and fixed_bounds_test.cpp (the documented edges of each primitive) are host-only.
mdptrack_add_host_test(fixed SOURCES fixed_test.cpp fixed_host_test.cpp fixed_bounds_test.cpp)
