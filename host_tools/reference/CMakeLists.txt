# host_tools/reference: the double-precision twins of lib/refine's engines (the corridor and
# the rollouts), and what the two share; tests/host/refine compares each with its engine.
target_sources(mdptrack_tools PRIVATE coarse_lookup.cpp corridor_reference.cpp
  rollout_reference.cpp)
