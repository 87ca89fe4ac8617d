# refine_test.cpp is portable (also a firmware test: tests/firmware/unit); refine_host_test.cpp
# and rollout_host_test.cpp (host_tools/reference double references, solved coarse model),
# corridor_bounds_test.cpp and rollout_bounds_test.cpp (the edges of their contracts) are
# host-only.
mdptrack_add_host_test(refine SOURCES refine_test.cpp refine_host_test.cpp rollout_host_test.cpp
  corridor_bounds_test.cpp rollout_bounds_test.cpp LIBS mdptrack_tools)
# The committed f405 benchmark cases must match what lib/refine computes on the host now.
target_link_libraries(refine_test PRIVATE mdptrack_table1)
target_include_directories(refine_test PRIVATE ${PROJECT_SOURCE_DIR}/firmware/apps/bench/generated)
