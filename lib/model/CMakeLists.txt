target_sources(mdptrack PRIVATE src/model_params.cpp)
