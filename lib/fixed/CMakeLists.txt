target_sources(mdptrack PRIVATE src/fixed_checks.cpp src/decimal.cpp)
