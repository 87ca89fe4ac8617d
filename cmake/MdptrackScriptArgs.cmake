# For the cmake -P scripts (MdptrackNmGuard.cmake, MdptrackQemuRun.cmake): their -D arguments.
#   mdptrack_require_script_args(<script> <name>...)
#     Fails with "<script>: -D<name>=... is required" for the first <name> not given.
include_guard(GLOBAL)

function(mdptrack_require_script_args script)
  foreach(required ${ARGN})
    if(NOT DEFINED ${required})
      message(FATAL_ERROR "${script}: -D${required}=... is required")
    endif()
  endforeach()
endfunction()
