# frame_test.cpp is portable (also a firmware test: tests/firmware/unit); frame_host_test.cpp
# (Eigen reference) is host-only.
mdptrack_add_host_test(frame SOURCES frame_test.cpp frame_host_test.cpp)
