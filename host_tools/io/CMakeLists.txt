# host_tools/io: how the host tools write files and start programs (see README.md of
# host_tools): output paths checked before work, writes through a temporary file renamed into
# place, child programs started with an argument vector (no shell).
target_sources(mdptrack_tools PRIVATE output_file.cpp process.cpp)
