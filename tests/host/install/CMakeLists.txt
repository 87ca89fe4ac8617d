# cmake --install of this build into a scratch prefix, then a separate project that uses
# find_package(mdptrack) and the C ABI.
# Packaging is checked in the plain host build only: a sanitizer build installs an
# instrumented archive that an integrator would never link.
if(MDPTRACK_SANITIZE)
  return()
endif()
set(prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
set(consumer_build ${CMAKE_CURRENT_BINARY_DIR}/consumer-build)
add_test(NAME host.install.install
  COMMAND ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --prefix ${prefix})
add_test(NAME host.install.configure
  COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/consumer -B ${consumer_build}
          -G Ninja -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
add_test(NAME host.install.build COMMAND ${CMAKE_COMMAND} --build ${consumer_build})
add_test(NAME host.install.run COMMAND ${consumer_build}/consumer)
set_tests_properties(host.install.install PROPERTIES FIXTURES_SETUP mdptrack_installed)
set_tests_properties(host.install.configure PROPERTIES
  FIXTURES_REQUIRED mdptrack_installed FIXTURES_SETUP mdptrack_consumer_configured)
set_tests_properties(host.install.build PROPERTIES
  FIXTURES_REQUIRED mdptrack_consumer_configured FIXTURES_SETUP mdptrack_consumer_built)
set_tests_properties(host.install.run PROPERTIES FIXTURES_REQUIRED mdptrack_consumer_built)

# The same integrator check with add_subdirectory(lib) + add_subdirectory(tables).
set(subdir_build ${CMAKE_CURRENT_BINARY_DIR}/subdir-consumer-build)
add_test(NAME host.install.subdir_configure
  COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/subdir_consumer -B ${subdir_build}
          -G Ninja -DMDPTRACK_SOURCE=${PROJECT_SOURCE_DIR} -DCMAKE_BUILD_TYPE=Release)
add_test(NAME host.install.subdir_build COMMAND ${CMAKE_COMMAND} --build ${subdir_build})
add_test(NAME host.install.subdir_run COMMAND ${subdir_build}/consumer)
set_tests_properties(host.install.subdir_configure PROPERTIES FIXTURES_SETUP mdptrack_subdir_cfg)
set_tests_properties(host.install.subdir_build PROPERTIES
  FIXTURES_REQUIRED mdptrack_subdir_cfg FIXTURES_SETUP mdptrack_subdir_built)
set_tests_properties(host.install.subdir_run PROPERTIES FIXTURES_REQUIRED mdptrack_subdir_built)
