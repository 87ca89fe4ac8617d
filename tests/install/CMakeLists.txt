# The integrator's routes, end to end, on the C app in c_app/ (guidance.c is the README's
# example, checked by docs.c_example):
#   host presets:
#     host.c_app          the C app built for the host; its output must equal c_app_expect.txt
#   host preset (not host-asan: it cross-builds, and its tool would be instrumented):
#     install.custom_airframe.*  the out-of-tree firmware project custom_airframe/ for another
#                         airframe (18 m/s, 80 m turn radius, another camera, small grid):
#                         clean, configure; build (mdptrack_add_policy_table solves and packs with
#                         this build's `mdptrack`); rebuild (must not solve again); run (its
#                         CTest: in QEMU, the guidance uses that airframe's actions);
#                         bad_configure + bad_build (a config the loader refuses stops the
#                         build with the loader's message)
#   firmware presets:
#     fw.c_app            the same sources as an in-tree image (c_app.elf, 4 KiB thread
#                         stack) in QEMU: output byte for byte c_app_expect.txt, so the MCU
#                         decides what the host decides
#     gate.c_app.size     c_app.elf (the online controller on Table I) within 80 KB of flash
#                         and 8 KiB of RAM, stacks included, and linking no corridor code
#                         (bench_c_app_size prints the same figures)
#     install.fw.*        `cmake --install` of this build into a scratch prefix, then the
#                         out-of-tree project firmware_consumer (find_package(mdptrack), this
#                         preset's float ABI): configure, build, and its own CTest, which runs
#                         the C app in QEMU with the installed mdptrack_add_qemu_test
#     install.fw_subdir.* the same C app from firmware_subdir_consumer (add_subdirectory of
#                         lib/, tables/, firmware/platform/)
set(c_app_dir ${CMAKE_CURRENT_SOURCE_DIR}/c_app)
set(c_app_expect ${c_app_dir}/c_app_expect.txt)
set(c_app_sources ${c_app_dir}/main.c ${c_app_dir}/guidance.c)

if(NOT MDPTRACK_FIRMWARE)
  add_executable(c_app_host ${c_app_sources} ${c_app_dir}/console_host.c)
  set_target_properties(c_app_host PROPERTIES LINKER_LANGUAGE CXX)
  target_link_libraries(c_app_host PRIVATE mdptrack_table1 mdptrack mdptrack_host
    mdptrack_warnings)
  add_test(NAME host.c_app
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:c_app_host> -DEXPECT=${c_app_expect}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_output.cmake)
  set_tests_properties(host.c_app PROPERTIES TIMEOUT 60 LABELS "install;float_abi")
  if(MDPTRACK_SANITIZE)
    return()
  endif()
  set(custom_dir ${CMAKE_CURRENT_SOURCE_DIR}/custom_airframe)
  set(custom_args -G Ninja -DCMAKE_BUILD_TYPE=MinSizeRel
    -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/arm-none-eabi.cmake
    -DMDPTRACK_BOARD=netduinoplus2 -DMDPTRACK_SOURCE=${PROJECT_SOURCE_DIR}
    -DMDPTRACK_TOOL=$<TARGET_FILE:mdptrack_cli>)
  if(CMAKE_CXX_COMPILER_LAUNCHER)
    list(APPEND custom_args -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
      -DCMAKE_C_COMPILER_LAUNCHER=${CMAKE_C_COMPILER_LAUNCHER})
  endif()
  set(custom_build ${CMAKE_CURRENT_BINARY_DIR}/custom-airframe-build)
  set(bad_build ${CMAKE_CURRENT_BINARY_DIR}/custom-airframe-bad-build)
  set(expect_build ${CMAKE_CURRENT_SOURCE_DIR}/expect_build.cmake)
  set(t install.custom_airframe)
  # A fresh build tree each run: the first build must solve, whatever an earlier run left.
  add_test(NAME ${t}.clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${custom_build})
  add_test(NAME ${t}.configure
    COMMAND ${CMAKE_COMMAND} -S ${custom_dir} -B ${custom_build} ${custom_args})
  add_test(NAME ${t}.build COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${custom_build}
    "-DREGEX=mdptrack table fast_uav: .*wrote [^ ]*fast_uav.policy: 3 speeds.*mdptrack table fast_uav: packed 3 speeds"
    -P ${expect_build})
  add_test(NAME ${t}.rebuild COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${custom_build}
    "-DREGEX=mdptrack table fast_uav: model hash 0x[0-9a-f]+ unchanged, not solved again"
    -P ${expect_build})
  add_test(NAME ${t}.run
    COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${custom_build} --output-on-failure
      --no-tests=error)
  add_test(NAME ${t}.bad_configure
    COMMAND ${CMAKE_COMMAND} -S ${custom_dir} -B ${bad_build} ${custom_args}
      -DCONFIG=${custom_dir}/configs/bad_airframe.json)
  add_test(NAME ${t}.bad_build COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${bad_build} -DMUST_FAIL=ON
    "-DREGEX=mdptrack table fast_uav: mdptrack solve:.*bad_airframe_airframe.json:.*speed_m_s.*0.5 outside"
    -P ${expect_build})
  set_tests_properties(${t}.clean PROPERTIES FIXTURES_SETUP custom_clean)
  set_tests_properties(${t}.configure PROPERTIES FIXTURES_REQUIRED custom_clean
    FIXTURES_SETUP custom_configured)
  set_tests_properties(${t}.build PROPERTIES FIXTURES_REQUIRED custom_configured
    FIXTURES_SETUP custom_built)
  set_tests_properties(${t}.rebuild PROPERTIES FIXTURES_REQUIRED custom_built
    FIXTURES_SETUP custom_rebuilt)
  set_tests_properties(${t}.run PROPERTIES FIXTURES_REQUIRED "custom_built;custom_rebuilt")
  set_tests_properties(${t}.bad_configure PROPERTIES FIXTURES_SETUP custom_bad_configured)
  set_tests_properties(${t}.bad_build PROPERTIES FIXTURES_REQUIRED custom_bad_configured)
  set_tests_properties(${t}.clean ${t}.configure ${t}.build ${t}.rebuild ${t}.run ${t}.bad_configure
    ${t}.bad_build PROPERTIES TIMEOUT 600 LABELS "install")
  return()
endif()

# In-tree image: the figures of the C app on this preset.
mdptrack_add_firmware(c_app SOURCES ${c_app_sources} ${c_app_dir}/console_qemu.c
  LIBS mdptrack_table1 mdptrack STACK_SIZE 4096)
mdptrack_add_qemu_test(NAME fw.c_app ELF c_app EXPECT ${c_app_expect} TIMEOUT 60)
# The integrator's footprint target for the online controller: lib plus Table I in at most
# 80 KB (81 920 B) of flash and 8 KiB of RAM. Flash is the image from the vector table to the
# end of the .data load image (code, rodata, .tables). RAM is every byte the image reserves in
# RAM, from its linker symbols: .data + .bss (c_app_static_ram_bytes, the 2 560 B tracker among
# them) plus the whole .stack block (c_app_stack_reserved_bytes: the 4 KiB thread stack given
# by STACK_SIZE above, its 256 B MPU guard inside it, and the 1 KiB exception stack); the
# layout (linker/mdptrack_layout.ld) places nothing else in RAM and has no heap. fw.c_app
# shows the 4 KiB are enough: an overflow faults at the guard and fails it. The online-only
# image links no corridor code (FORBID: the corridor has its own init).
set(c_app_size_command ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DELF=$<TARGET_FILE:c_app>
  -DFLASH_BUDGET=81920 -DRAM_BUDGET=8192 -DPREFIX=c_app_ -DFORBID=CorridorRefiner
  -P ${PROJECT_SOURCE_DIR}/firmware/apps/bench/size_gate.cmake)
mdptrack_add_bench(c_app_size COMMAND ${c_app_size_command} DEPENDS c_app)
add_test(NAME gate.c_app.size COMMAND ${c_app_size_command})
set_tests_properties(gate.c_app.size PROPERTIES TIMEOUT 60 LABELS "firmware;gate;float_abi")
set_tests_properties(fw.c_app PROPERTIES LABELS "firmware;qemu;float_abi")

# Out-of-tree consumers, configured with this preset's toolchain, board and float ABI.
set(consumer_args -G Ninja -DCMAKE_BUILD_TYPE=MinSizeRel
  -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/arm-none-eabi.cmake
  -DMDPTRACK_BOARD=${MDPTRACK_BOARD} -DMDPTRACK_FLOAT_ABI=${MDPTRACK_FLOAT_ABI})
if(CMAKE_CXX_COMPILER_LAUNCHER)
  list(APPEND consumer_args -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
    -DCMAKE_C_COMPILER_LAUNCHER=${CMAKE_C_COMPILER_LAUNCHER})
endif()

# Tests install.<prefix>.configure, .build and .run (the consumer's own CTest), each needing
# the one before; configure also needs the fixture `requires` when it is not empty.
function(_mdptrack_add_firmware_consumer prefix source_dir requires)
  set(test install.${prefix})
  set(build_dir ${CMAKE_CURRENT_BINARY_DIR}/${prefix}-build)
  add_test(NAME ${test}.configure
    COMMAND ${CMAKE_COMMAND} -S ${source_dir} -B ${build_dir} ${consumer_args} ${ARGN})
  add_test(NAME ${test}.build COMMAND ${CMAKE_COMMAND} --build ${build_dir})
  add_test(NAME ${test}.run
    COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${build_dir} --output-on-failure
      --no-tests=error)
  if(requires)
    set_tests_properties(${test}.configure PROPERTIES FIXTURES_REQUIRED ${requires})
  endif()
  set_tests_properties(${test}.configure PROPERTIES FIXTURES_SETUP ${prefix}_configured)
  set_tests_properties(${test}.build PROPERTIES
    FIXTURES_REQUIRED ${prefix}_configured FIXTURES_SETUP ${prefix}_built)
  set_tests_properties(${test}.run PROPERTIES FIXTURES_REQUIRED ${prefix}_built)
  set_tests_properties(${test}.configure ${test}.build ${test}.run PROPERTIES
    TIMEOUT 300 LABELS "install;float_abi")
endfunction()

set(prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
add_test(NAME install.fw.install
  COMMAND ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --prefix ${prefix})
set_tests_properties(install.fw.install PROPERTIES FIXTURES_SETUP mdptrack_fw_installed
  TIMEOUT 60 LABELS "install;float_abi")
_mdptrack_add_firmware_consumer(fw ${CMAKE_CURRENT_SOURCE_DIR}/firmware_consumer
  mdptrack_fw_installed -DCMAKE_PREFIX_PATH=${prefix})
_mdptrack_add_firmware_consumer(fw_subdir ${CMAKE_CURRENT_SOURCE_DIR}/firmware_subdir_consumer
  "" -DMDPTRACK_SOURCE=${PROJECT_SOURCE_DIR})
