# host_tools/refine: the double-precision reference of lib/refine.
target_sources(mdptrack_tools PRIVATE refine_reference.cpp)
