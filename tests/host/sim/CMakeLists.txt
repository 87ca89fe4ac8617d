mdptrack_add_host_test(sim SOURCES scenario_test.cpp metrics_test.cpp controller_test.cpp
  table2_test.cpp oracle_test.cpp twin_test.cpp ${MDPTRACK_SIM_FIXTURES} LIBS mdptrack_tools)
# The full-length, 20-seed Table II regression (online vs lookup and baselines): unsanitized
# host builds only (about 20 s there; minutes under ASan).
if(NOT MDPTRACK_SANITIZE)
  mdptrack_add_host_test(sim_full SOURCES table2_full_test.cpp LIBS mdptrack_tools)
endif()
# The air mass, the observation rate, npfg and the sim command's refusals (runs the binary).
mdptrack_add_host_test(sim_wind SOURCES wind_test.cpp LIBS mdptrack_tools)
add_dependencies(sim_wind_test mdptrack_cli)
target_compile_definitions(sim_wind_test PRIVATE MDPTRACK_CLI_PATH="$<TARGET_FILE:mdptrack_cli>")
