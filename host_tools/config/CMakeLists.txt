target_sources(mdptrack_tools PRIVATE default_paths.cpp)
