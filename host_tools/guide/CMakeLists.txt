# host_tools/guide: the `mdptrack guide` line protocol (README.md), the session that feeds a
# controller line by line, and the subcommand.
target_sources(mdptrack_tools PRIVATE protocol.cpp session.cpp guide_command.cpp)
