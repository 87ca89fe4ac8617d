# estimate_test.cpp is portable (also a firmware test: tests/firmware/unit);
# estimate_host_test.cpp (Eigen and long double references) is host-only.
mdptrack_add_host_test(estimate SOURCES estimate_test.cpp estimate_host_test.cpp)
