# mdptrack_add_policy_table(<target> CONFIG <model config .json> [NAME <name>])
#
# Adds a policy table for another airframe, camera or grid to <target> (an executable or
# library of C or C++ sources): at build time `mdptrack solve` solves the config and
# `mdptrack pack --out-c` packs it into <binary dir>/mdptrack_tables/<name>/mdptrack/tables/
# <name>.c and <name>.h, which are compiled into <target>; include
# "mdptrack/tables/<name>.h" and pass mdptrack_<name>_data() and mdptrack_<name>_size() to
# mdptrack_tracker_init. NAME defaults to the config's file stem and must be a C name (a-z,
# 0-9, _, starting with a letter).
#
# Cached by model hash: each build asks `mdptrack solve --model-hash` for the config's hash
# (milliseconds) and solves and packs again only when it differs from the hash of the last
# solve, so a rebuild never solves again and an edit of any file the config composes (airframe,
# sensor, grid) does. A config the solver refuses fails the build with the solver's message.
#
# The host tool: MDPTRACK_TOOL (path to the host `mdptrack` executable), else `mdptrack` on
# PATH or in <prefix>/bin of CMAKE_PREFIX_PATH (a host build's `cmake --install`).
include_guard(GLOBAL)
set(MDPTRACK_POLICY_TABLE_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/MdptrackPolicyTableRun.cmake)

function(mdptrack_add_policy_table target)
  cmake_parse_arguments(ARG "" "CONFIG;NAME" "" ${ARGN})
  if(NOT TARGET ${target})
    message(FATAL_ERROR "mdptrack_add_policy_table: '${target}' is not a target")
  endif()
  if(NOT ARG_CONFIG)
    message(FATAL_ERROR "mdptrack_add_policy_table(${target}): CONFIG is required")
  endif()
  get_filename_component(config ${ARG_CONFIG} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
  if(NOT EXISTS ${config})
    message(FATAL_ERROR "mdptrack_add_policy_table(${target}): config ${config} does not exist")
  endif()
  if(ARG_NAME)
    set(name ${ARG_NAME})
  else()
    get_filename_component(name ${config} NAME_WE)
  endif()
  if(NOT name MATCHES "^[a-z][a-z0-9_]*$")
    message(FATAL_ERROR "mdptrack_add_policy_table(${target}): NAME '${name}' is not a C name "
      "(a-z, 0-9, _, starting with a letter)")
  endif()
  if(NOT MDPTRACK_TOOL)
    find_program(MDPTRACK_TOOL mdptrack NO_CMAKE_FIND_ROOT_PATH
      DOC "the host mdptrack executable (solve, pack)")
  endif()
  if(NOT MDPTRACK_TOOL)
    message(FATAL_ERROR "mdptrack_add_policy_table(${target}): the host tool `mdptrack` was not "
      "found: set MDPTRACK_TOOL to it (e.g. build/host/bin/mdptrack) or put its install prefix "
      "in CMAKE_PREFIX_PATH")
  endif()
  set(dir ${CMAKE_BINARY_DIR}/mdptrack_tables/${name})
  set(source ${dir}/mdptrack/tables/${name}.c)
  set(header ${dir}/mdptrack/tables/${name}.h)
  add_custom_target(mdptrack_table_${name}
    COMMAND ${CMAKE_COMMAND} -DTOOL=${MDPTRACK_TOOL} -DCONFIG=${config} -DDIR=${dir}
      -DNAME=${name} -P ${MDPTRACK_POLICY_TABLE_SCRIPT}
    BYPRODUCTS ${source} ${header}
    COMMENT "mdptrack table ${name} from ${config}"
    VERBATIM)
  add_dependencies(${target} mdptrack_table_${name})
  target_sources(${target} PRIVATE ${source})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${dir}>)
endfunction()
