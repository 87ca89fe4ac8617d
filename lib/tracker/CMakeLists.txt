target_sources(mdptrack PRIVATE src/version.cpp)
