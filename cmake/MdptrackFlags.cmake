# Interface targets that carry the project's compile policy.
#   mdptrack_warnings: strict warnings, as errors, for our own code (host and target).
#   mdptrack_embedded: the rules for code that may be flashed (lib/, firmware/):
#                      no exceptions, RTTI or thread-safe statics; sections for --gc-sections.
#   mdptrack_host:     host-only options (sanitizers when MDPTRACK_SANITIZE is ON).
# MDPTRACK_COVERAGE (the host-coverage preset) instruments lib/ for gcov, unoptimised so that
# lines and branches map to the source, and links every binary with the gcov runtime.
option(MDPTRACK_SANITIZE "Build host code with ASan and UBSan" OFF)
option(MDPTRACK_COVERAGE "Instrument lib/ for gcov (host only)" OFF)
if(MDPTRACK_COVERAGE)
  add_link_options(--coverage)
endif()

add_library(mdptrack_warnings INTERFACE)
target_compile_options(mdptrack_warnings INTERFACE
  -Wall -Wextra -Werror -Wshadow -Wconversion -Wsign-conversion -Wdouble-promotion -Wvla
  -Wcast-align -Wimplicit-fallthrough
  $<$<COMPILE_LANGUAGE:CXX>:-Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual>)

add_library(mdptrack_embedded INTERFACE)
target_compile_options(mdptrack_embedded INTERFACE
  -ffunction-sections -fdata-sections
  $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit>)

add_library(mdptrack_host INTERFACE)
if(MDPTRACK_SANITIZE)
  target_compile_options(mdptrack_host INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(mdptrack_host INTERFACE -fsanitize=address,undefined)
  # The library is part of every host binary, so it is instrumented too.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
