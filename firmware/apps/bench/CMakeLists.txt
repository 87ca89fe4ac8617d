# Benchmark firmware: `cmake --build --preset <firmware preset> --target bench` runs them.
mdptrack_add_firmware(platform_bench SOURCES platform_bench.cpp)
mdptrack_add_firmware_bench(platform ELF platform_bench)
