# cmake --install of this build into a scratch prefix, then a separate project that uses
# find_package(mdptrack) and the C ABI.
# Packaging is checked in the plain host build only: a sanitizer or coverage build installs an
# instrumented archive that an integrator would never link (and that needs the gcov runtime).
if(MDPTRACK_SANITIZE OR MDPTRACK_COVERAGE)
  return()
endif()

# Configures, builds and runs the consumer project in <source_dir> (its executable `consumer`)
# as the tests host.install.<prefix>configure, <prefix>build and <prefix>run, each needing the
# one before; configure also needs the fixture `requires` when it is not empty. The remaining
# arguments go to the configure step, before -DCMAKE_BUILD_TYPE=Release.
function(_mdptrack_add_consumer_tests prefix source_dir build_dir requires)
  set(test host.install.${prefix})
  set(fixture mdptrack_${prefix}consumer)
  add_test(NAME ${test}configure
    COMMAND ${CMAKE_COMMAND} -S ${source_dir} -B ${build_dir} -G Ninja ${ARGN}
            -DCMAKE_BUILD_TYPE=Release)
  add_test(NAME ${test}build COMMAND ${CMAKE_COMMAND} --build ${build_dir})
  add_test(NAME ${test}run COMMAND ${build_dir}/consumer)
  if(requires)
    set_tests_properties(${test}configure PROPERTIES FIXTURES_REQUIRED ${requires})
  endif()
  set_tests_properties(${test}configure PROPERTIES FIXTURES_SETUP ${fixture}_configured)
  set_tests_properties(${test}build PROPERTIES
    FIXTURES_REQUIRED ${fixture}_configured FIXTURES_SETUP ${fixture}_built)
  set_tests_properties(${test}run PROPERTIES FIXTURES_REQUIRED ${fixture}_built)
endfunction()

set(prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
add_test(NAME host.install.install
  COMMAND ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --prefix ${prefix})
set_tests_properties(host.install.install PROPERTIES FIXTURES_SETUP mdptrack_installed)
_mdptrack_add_consumer_tests("" ${CMAKE_CURRENT_SOURCE_DIR}/consumer
  ${CMAKE_CURRENT_BINARY_DIR}/consumer-build mdptrack_installed -DCMAKE_PREFIX_PATH=${prefix})

# The same integrator check with add_subdirectory(lib) + add_subdirectory(tables).
_mdptrack_add_consumer_tests(subdir_ ${CMAKE_CURRENT_SOURCE_DIR}/subdir_consumer
  ${CMAKE_CURRENT_BINARY_DIR}/subdir-consumer-build "" -DMDPTRACK_SOURCE=${PROJECT_SOURCE_DIR})
