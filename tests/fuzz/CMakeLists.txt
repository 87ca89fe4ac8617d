# libFuzzer targets (clang only); each runs for a bounded time as a CTest test.
