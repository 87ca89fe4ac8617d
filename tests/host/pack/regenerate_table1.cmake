# cmake -DMDPTRACK=<mdptrack> -DCONFIG=<table1.json> -DGENERATED=<tables/generated> -DWORK=<dir>
#   -P regenerate_table1.cmake
# Solves and packs the Table I config into WORK and requires table1.{bin,cpp,hpp} to be
# byte-identical to the committed files in GENERATED.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${MDPTRACK} solve --config ${CONFIG} --out ${WORK}/table1.policy
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "mdptrack solve failed (${rc})")
endif()
execute_process(COMMAND ${MDPTRACK} pack --policy ${WORK}/table1.policy --config ${CONFIG}
  --out-bin ${WORK}/table1.bin --out-cpp ${WORK}/table1.cpp RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "mdptrack pack failed (${rc})")
endif()
foreach(f table1.bin table1.cpp table1.hpp)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/${f} ${GENERATED}/${f}
    RESULT_VARIABLE differs)
  if(NOT differs EQUAL 0)
    message(FATAL_ERROR "${f} regenerated from ${CONFIG} differs from the committed ${GENERATED}/${f}")
  endif()
  message(STATUS "${f}: byte-identical")
endforeach()
