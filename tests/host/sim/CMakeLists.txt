mdptrack_add_host_test(sim SOURCES scenario_test.cpp metrics_test.cpp controller_test.cpp
  table2_test.cpp oracle_test.cpp LIBS mdptrack_tools)
