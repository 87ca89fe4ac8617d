# frame_test.cpp is portable (also a firmware test: tests/firmware/unit); frame_host_test.cpp
# (Eigen reference) and frame_bounds_test.cpp (the edges of the inputs) are host-only.
mdptrack_add_host_test(frame SOURCES frame_test.cpp frame_host_test.cpp frame_bounds_test.cpp)
