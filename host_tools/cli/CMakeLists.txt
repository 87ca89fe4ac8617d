# The one `mdptrack` binary: subcommands solve, pack, sim, guide.
add_executable(mdptrack_cli main.cpp)
set_target_properties(mdptrack_cli PROPERTIES OUTPUT_NAME mdptrack)
target_link_libraries(mdptrack_cli PRIVATE mdptrack_tools CLI11::CLI11 mdptrack_warnings)
# Installed with the host package: the tool mdptrack_add_policy_table() runs at build time.
install(TARGETS mdptrack_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
