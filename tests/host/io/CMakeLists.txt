# Tests of host_tools/io (bounded reads, output paths, whole-or-nothing writes, programs started
# without a shell) and of how the `mdptrack` commands use it: the real binary run on hostile
# file names, folders and endless devices as inputs, clashing and unwritable outputs.
mdptrack_add_host_test(io SOURCES input_file_test.cpp output_file_test.cpp process_test.cpp
  commands_test.cpp
  LIBS mdptrack_tools)
add_dependencies(io_test mdptrack_cli)
target_compile_definitions(io_test PRIVATE MDPTRACK_CLI_PATH="$<TARGET_FILE:mdptrack_cli>"
  MDPTRACK_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/tables/configs")

# A whole process: `mdptrack guide` whose stdout is a full disk must fail, not exit 0.
add_test(NAME host.io_guide_full_stdout
  COMMAND ${CMAKE_COMMAND}
    -DMDPTRACK=$<TARGET_FILE:mdptrack_cli>
    -DREQUESTS=${PROJECT_SOURCE_DIR}/tests/firmware/guide/paper_requests.txt
    -P ${CMAKE_CURRENT_SOURCE_DIR}/guide_full_stdout.cmake)
