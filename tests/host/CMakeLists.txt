# CppUTest host tests. One executable per unit folder; each is one CTest test.
find_package(CppUTest REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)

add_library(mdptrack_test_main STATIC support/test_main.cpp)
target_link_libraries(mdptrack_test_main PUBLIC CppUTest::CppUTest mdptrack_host)
# Shared fixtures: #include "support/<file>.hpp" (small_models.hpp is header-only; the sim
# fixtures are compiled into the tests that use them: support/sim_fixtures.cpp).
target_include_directories(mdptrack_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set(MDPTRACK_SIM_FIXTURES ${CMAKE_CURRENT_SOURCE_DIR}/support/sim_fixtures.cpp)
target_compile_definitions(mdptrack_test_main PUBLIC MDPTRACK_PROJECT_VERSION="${PROJECT_VERSION}")
# Coverage build: the tests are instrumented too, unoptimised like lib/. A test that calls an
# inline lib/ function (a constructor, a fixed-point operator) emits its own copy, and the linker
# keeps that copy rather than lib/'s: uninstrumented, it would hide what the tests run.
if(MDPTRACK_COVERAGE)
  target_compile_options(mdptrack_test_main PUBLIC --coverage -O0 -fprofile-update=atomic
    -fprofile-abs-path)
endif()

# mdptrack_add_host_test(<name> SOURCES <files...> [LIBS <targets...>])
# Builds bin/<name>_test and registers it as the CTest test host.<name>.
function(mdptrack_add_host_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name}_test ${ARG_SOURCES})
  target_link_libraries(${name}_test PRIVATE mdptrack_test_main mdptrack mdptrack_warnings
    Eigen3::Eigen ${ARG_LIBS})
  add_test(NAME host.${name} COMMAND ${name}_test -v)
endfunction()

foreach(unit fixed model table frame estimate refine tracker solve pack reference sim guide io gen
    e2e install layers)
  add_subdirectory(${unit})
endforeach()
