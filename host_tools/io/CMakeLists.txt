# host_tools/io: how the host tools read and write files and start programs (see README.md of
# host_tools): inputs read with a cap taken from their format, output paths checked before
# work, writes through a temporary file renamed into place, child programs started with an
# argument vector (no shell).
target_sources(mdptrack_tools PRIVATE input_file.cpp output_file.cpp process.cpp)
