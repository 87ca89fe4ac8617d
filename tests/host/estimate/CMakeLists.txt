# estimate_test.cpp and motion_test.cpp are portable (also firmware tests: tests/firmware/unit);
# estimate_host_test.cpp (Eigen and long double references) is host-only.
mdptrack_add_host_test(estimate SOURCES estimate_test.cpp motion_test.cpp estimate_host_test.cpp)
