# mdptrack_platform: the platform seam for Cortex-M under QEMU (see ../README.md).
add_library(mdptrack_platform STATIC
  src/startup.cpp
  src/faults.cpp
  src/console.cpp
  src/insn_counter.cpp
  src/stack_paint.cpp)
target_include_directories(mdptrack_platform PUBLIC include)
target_compile_features(mdptrack_platform PUBLIC cxx_std_20)
target_compile_definitions(mdptrack_platform PRIVATE
  MDPTRACK_SYSTICK_HZ=${MDPTRACK_SYSTICK_HZ}
  MDPTRACK_ICOUNT_SHIFT=${MDPTRACK_ICOUNT_SHIFT})
target_link_libraries(mdptrack_platform PRIVATE mdptrack_warnings mdptrack_embedded)
