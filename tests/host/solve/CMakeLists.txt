# Tests of host_tools/solve (transition, policy iteration, policy file, regimes) and
# host_tools/config (model configs).
mdptrack_add_host_test(solve
  SOURCES transition_test.cpp evaluation_test.cpp solver_test.cpp regime_test.cpp
          policy_file_test.cpp config_test.cpp
  LIBS mdptrack_tools)
