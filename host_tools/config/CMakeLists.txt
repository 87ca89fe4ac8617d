target_sources(mdptrack_tools PRIVATE default_paths.cpp model_config.cpp)
