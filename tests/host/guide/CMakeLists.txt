mdptrack_add_host_test(guide SOURCES protocol_test.cpp session_test.cpp cli_test.cpp
  LIBS mdptrack_tools)
# cli_test pipes files through the real binary.
add_dependencies(guide_test mdptrack_cli)
target_compile_definitions(guide_test PRIVATE MDPTRACK_CLI_PATH="$<TARGET_FILE:mdptrack_cli>")
