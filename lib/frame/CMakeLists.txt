target_sources(mdptrack PRIVATE src/target_frame.cpp)
