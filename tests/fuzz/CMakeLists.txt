# libFuzzer targets (clang only); each runs for a bounded time as a CTest test.
# CI's host builds use GCC, so the fuzzers are compiled by a separate clang++ invocation
# (clang++-14 or clang++, found at configure time) straight from the sources they test. clang is
# one of the packages tests/run_all installs (cmake/debian-packages.txt), so a machine without it
# fails to configure rather than silently skipping the fuzzers.
find_program(MDPTRACK_CLANGXX NAMES clang++-14 clang++)
if(NOT MDPTRACK_CLANGXX)
  message(FATAL_ERROR "tests/fuzz: no clang++ found (install the Debian package clang, or run "
    "tests/run_all, which installs it)")
endif()

set(MDPTRACK_FUZZ_SECONDS 20 CACHE STRING "Run time of each fuzz test (-max_total_time)")
set(MDPTRACK_FUZZ_BENCH_RUNS 1000000 CACHE STRING "Executions of each fuzz target in bench_fuzz")
set(src ${PROJECT_SOURCE_DIR})
set(table_sources
  ${src}/lib/model/src/model_params.cpp
  ${src}/lib/table/src/crc32.cpp
  ${src}/lib/table/src/table_format.cpp
  ${src}/lib/table/src/policy_table.cpp
  ${src}/lib/table/src/table_scrub.cpp)
set(pack_sources ${src}/host_tools/pack/encoder.cpp ${src}/host_tools/pack/synthetic_policy.cpp)
file(GLOB_RECURSE fuzz_headers ${src}/lib/*.hpp ${src}/host_tools/*.hpp
  ${src}/firmware/apps/guide/*.hpp ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
set(fuzz_flags -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
foreach(module fixed model table frame estimate refine tracker)
  list(APPEND fuzz_flags -I${src}/lib/${module}/include)
endforeach()
list(APPEND fuzz_flags -I${src}/host_tools -I${CMAKE_CURRENT_SOURCE_DIR})

# Seed corpora: the committed table, a small table, truncations and corruptions (the table
# targets); a small .policy file and its truncations; CSV tracks; the committed configs.
add_executable(table_fuzz_seeds table_fuzz_seeds.cpp)
target_link_libraries(table_fuzz_seeds PRIVATE mdptrack_tools mdptrack_warnings)
add_executable(host_fuzz_seeds host_fuzz_seeds.cpp)
target_link_libraries(host_fuzz_seeds PRIVATE mdptrack_tools mdptrack_warnings)
set(table_seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds)
set(policy_seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds_policy)
set(track_seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds_track)
set(config_seeds ${src}/tables/configs)
add_custom_command(OUTPUT ${table_seeds}/small.bin
  COMMAND ${CMAKE_COMMAND} -E make_directory ${table_seeds}
  COMMAND table_fuzz_seeds ${table_seeds} ${src}/tables/generated/table1.bin
  DEPENDS table_fuzz_seeds ${src}/tables/generated/table1.bin
  COMMENT "table fuzz seed corpus")
add_custom_command(OUTPUT ${policy_seeds}/small.policy ${track_seeds}/valid.csv
  COMMAND host_fuzz_seeds ${policy_seeds} ${track_seeds}
  DEPENDS host_fuzz_seeds
  COMMENT "policy and track fuzz seed corpora")
add_custom_target(fuzz_seeds DEPENDS ${table_seeds}/small.bin ${policy_seeds}/small.policy
  ${track_seeds}/valid.csv)

# mdptrack_fuzz_target(<name> SEEDS <dir> SOURCES <files...> [DEFINES <-D...>]): the libFuzzer
# binary bin/<name> from tests/fuzz/<name>.cpp and the sources it tests, the CTest
# fuzz.<name> (MDPTRACK_FUZZ_SECONDS, ASan + UBSan, any finding fails it), and its part of
# bench_fuzz.
set(fuzz_targets)
set(fuzz_bench_commands)
set(fuzz_corpora)
function(mdptrack_fuzz_target name)
  cmake_parse_arguments(ARG "" "SEEDS" "SOURCES;DEFINES;INCLUDES" ${ARGN})
  list(TRANSFORM ARG_INCLUDES PREPEND -I)
  set(exe ${CMAKE_BINARY_DIR}/bin/${name})
  add_custom_command(OUTPUT ${exe}
    COMMAND ${MDPTRACK_CLANGXX} ${fuzz_flags} ${ARG_DEFINES} ${ARG_INCLUDES}
      ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp
      ${ARG_SOURCES} -o ${exe}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp ${ARG_SOURCES} ${fuzz_headers}
    COMMENT "clang++ libFuzzer ${name}" VERBATIM)
  add_custom_target(${name} ALL DEPENDS ${exe})
  add_dependencies(${name} fuzz_seeds)
  # The first corpus directory receives new inputs; the seeds stay untouched.
  set(work ${CMAKE_CURRENT_BINARY_DIR}/${name}_corpus)
  add_test(NAME fuzz.${name}
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
      ${exe} -max_total_time=${MDPTRACK_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=1024
      -print_final_stats=1 ${work} ${ARG_SEEDS})
  set_tests_properties(fuzz.${name} PROPERTIES TIMEOUT 120 FIXTURES_REQUIRED fuzz_corpus_dirs)
  set(fuzz_targets ${fuzz_targets} ${name} PARENT_SCOPE)
  set(fuzz_corpora ${fuzz_corpora} ${work} PARENT_SCOPE)
  # The bench keys name the target without its fuzz_ prefix: fuzz_table_load_execs.
  string(REGEX REPLACE "^fuzz_" "" key ${name})
  set(fuzz_bench_commands ${fuzz_bench_commands} COMMAND ${CMAKE_COMMAND} -DFUZZER=${exe}
    -DNAME=${key} -DRUNS=${MDPTRACK_FUZZ_BENCH_RUNS}
    -DCORPUS=${CMAKE_CURRENT_BINARY_DIR}/${name}_bench_corpus -DSEEDS=${ARG_SEEDS}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_bench.cmake PARENT_SCOPE)
endfunction()

mdptrack_fuzz_target(fuzz_table_load SEEDS ${table_seeds} SOURCES ${table_sources})
mdptrack_fuzz_target(fuzz_table_action SEEDS ${table_seeds}
  SOURCES ${table_sources} ${pack_sources})
mdptrack_fuzz_target(fuzz_table_upset SEEDS ${table_seeds}
  SOURCES ${table_sources} ${pack_sources})
mdptrack_fuzz_target(fuzz_policy_file SEEDS ${policy_seeds}
  SOURCES ${src}/host_tools/solve/policy_file.cpp ${src}/host_tools/io/output_file.cpp
    ${src}/lib/model/src/model_params.cpp)
mdptrack_fuzz_target(fuzz_model_config SEEDS ${config_seeds}
  SOURCES ${src}/host_tools/config/model_config.cpp ${src}/host_tools/io/input_file.cpp
    ${src}/lib/model/src/model_params.cpp
  DEFINES -DMDPTRACK_FUZZ_CONFIGS_DIR="${config_seeds}")
# The guide line seeds: one file per line of the firmware protocol test's input.
set(guide_seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds_guide)
file(MAKE_DIRECTORY ${guide_seeds})
file(STRINGS ${src}/tests/firmware/guide/guide_input.txt guide_lines)
set(guide_seed_index 0)
foreach(line IN LISTS guide_lines)
  file(WRITE ${guide_seeds}/line_${guide_seed_index}.txt "${line}")
  math(EXPR guide_seed_index "${guide_seed_index} + 1")
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${src}/tests/firmware/guide/guide_input.txt)
# Differential: the host's and the firmware's guide line parsers on the same bytes.
mdptrack_fuzz_target(fuzz_guide_line SEEDS ${guide_seeds}
  SOURCES ${src}/host_tools/guide/protocol.cpp ${src}/firmware/apps/guide/guide_protocol.cpp
    ${src}/lib/fixed/src/decimal.cpp
  INCLUDES ${src}/firmware/apps/guide)
mdptrack_fuzz_target(fuzz_csv_track SEEDS ${track_seeds}
  SOURCES ${src}/host_tools/sim/scenario.cpp ${src}/host_tools/io/input_file.cpp)

# `cmake --build --preset host --target bench_fuzz`: each target for MDPTRACK_FUZZ_BENCH_RUNS
# executions, printing fuzz_<name>_execs and fuzz_<name>_findings (<name>: the target less its
# fuzz_ prefix, e.g. fuzz_guide_line_execs).
add_custom_target(bench_fuzz ${fuzz_bench_commands} WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
  USES_TERMINAL COMMENT "benchmark fuzz")
add_dependencies(bench_fuzz ${fuzz_targets})
add_dependencies(bench bench_fuzz)
add_test(NAME fuzz.corpus_dirs COMMAND ${CMAKE_COMMAND} -E make_directory ${fuzz_corpora})
set_tests_properties(fuzz.corpus_dirs PROPERTIES FIXTURES_SETUP fuzz_corpus_dirs)
