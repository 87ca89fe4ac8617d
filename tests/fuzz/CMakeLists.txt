# libFuzzer targets (clang only); each runs for a bounded time as a CTest test.
# CI's host builds use GCC, so the fuzzers are compiled by a separate clang++ invocation
# (clang++-14 or clang++, found at configure time) straight from the sources they test; without
# clang the fuzz tests are skipped with a configure message.
find_program(MDPTRACK_CLANGXX NAMES clang++-14 clang++)
if(NOT MDPTRACK_CLANGXX)
  message(STATUS "tests/fuzz: no clang++ found, table fuzzers not built")
  return()
endif()

set(MDPTRACK_FUZZ_SECONDS 20 CACHE STRING "Run time of each fuzz test (-max_total_time)")
set(src ${PROJECT_SOURCE_DIR})
set(fuzz_lib_sources
  ${src}/lib/model/src/model_params.cpp
  ${src}/lib/table/src/crc32.cpp
  ${src}/lib/table/src/table_format.cpp
  ${src}/lib/table/src/policy_table.cpp)
file(GLOB fuzz_headers ${src}/lib/model/include/mdptrack/model/*.hpp
  ${src}/lib/table/include/mdptrack/table/*.hpp ${src}/host_tools/pack/*.hpp
  ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
set(fuzz_flags -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined
  -fno-sanitize-recover=all -I${src}/lib/model/include -I${src}/lib/table/include
  -I${src}/host_tools -I${CMAKE_CURRENT_SOURCE_DIR})

# Seed corpus: the committed table, a small table, truncations and corruptions.
add_executable(table_fuzz_seeds table_fuzz_seeds.cpp)
target_link_libraries(table_fuzz_seeds PRIVATE mdptrack_tools mdptrack_warnings)
set(seed_dir ${CMAKE_CURRENT_BINARY_DIR}/seeds)
add_custom_command(OUTPUT ${seed_dir}/small.bin
  COMMAND ${CMAKE_COMMAND} -E make_directory ${seed_dir}
  COMMAND table_fuzz_seeds ${seed_dir} ${src}/tables/generated/table1.bin
  DEPENDS table_fuzz_seeds ${src}/tables/generated/table1.bin
  COMMENT "table fuzz seed corpus")

foreach(target fuzz_table_load fuzz_table_action)
  set(extra)
  if(target STREQUAL fuzz_table_action)
    set(extra ${src}/host_tools/pack/encoder.cpp ${src}/host_tools/pack/synthetic_policy.cpp)
  endif()
  set(exe ${CMAKE_BINARY_DIR}/bin/${target})
  add_custom_command(OUTPUT ${exe}
    COMMAND ${MDPTRACK_CLANGXX} ${fuzz_flags} ${CMAKE_CURRENT_SOURCE_DIR}/${target}.cpp
      ${fuzz_lib_sources} ${extra} -o ${exe}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${target}.cpp ${fuzz_lib_sources} ${extra} ${fuzz_headers}
    COMMENT "clang++ libFuzzer ${target}")
  add_custom_target(${target} ALL DEPENDS ${exe} ${seed_dir}/small.bin)
  # The first corpus directory receives new inputs; the seeds stay untouched.
  set(work ${CMAKE_CURRENT_BINARY_DIR}/${target}_corpus)
  add_test(NAME fuzz.${target}
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
      ${exe} -max_total_time=${MDPTRACK_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=1024
      -print_final_stats=1 ${work} ${seed_dir})
  set_tests_properties(fuzz.${target} PROPERTIES TIMEOUT 120
    FIXTURES_REQUIRED fuzz_corpus_dirs)
endforeach()
add_test(NAME fuzz.corpus_dirs COMMAND ${CMAKE_COMMAND} -E make_directory
  ${CMAKE_CURRENT_BINARY_DIR}/fuzz_table_load_corpus
  ${CMAKE_CURRENT_BINARY_DIR}/fuzz_table_action_corpus)
set_tests_properties(fuzz.corpus_dirs PROPERTIES FIXTURES_SETUP fuzz_corpus_dirs)
