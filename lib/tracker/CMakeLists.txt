target_sources(mdptrack PRIVATE src/version.cpp src/tracker.cpp src/c_api.cpp)
