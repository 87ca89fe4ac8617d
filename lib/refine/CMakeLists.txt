# lib/refine: online fine-grid refinement in fixed point (see README.md).
target_sources(mdptrack PRIVATE src/refiner.cpp)
