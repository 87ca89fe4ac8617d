# estimate_test.cpp and motion_test.cpp are portable (also firmware tests: tests/firmware/unit);
# estimate_host_test.cpp (Eigen and long double references) and estimate_bounds_test.cpp (the
# edges of each input) are host-only.
mdptrack_add_host_test(estimate SOURCES estimate_test.cpp motion_test.cpp estimate_host_test.cpp
  estimate_bounds_test.cpp)
