# host_tools/: the double-precision reference and the `mdptrack` command (see README.md).
# `mdptrack_tools` is a static library of everything but main(); tests link it.
# Each subfolder adds its sources with target_sources(mdptrack_tools PRIVATE ...).
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

add_library(mdptrack_tools STATIC)
target_include_directories(mdptrack_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mdptrack_tools
  PUBLIC mdptrack nlohmann_json::nlohmann_json Threads::Threads mdptrack_host
  PRIVATE mdptrack_warnings)
target_compile_definitions(mdptrack_tools PUBLIC
  MDPTRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

foreach(part config io solve pack reference sim guide study gen)
  add_subdirectory(${part})
endforeach()

add_subdirectory(cli)
