# cmake -DMDPTRACK=<mdptrack> -DSTEM=<table1|table_wind> -DCONFIG=<config .json>
#   -DGENERATED=<tables/generated> -DWORK=<dir> -P regenerate_table.cmake
# Solves and packs the config into WORK and requires <STEM>.{bin,cpp,hpp} to be byte-identical
# to the committed files in GENERATED.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${MDPTRACK} solve --config ${CONFIG} --out ${WORK}/${STEM}.policy
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "mdptrack solve failed (${rc})")
endif()
execute_process(COMMAND ${MDPTRACK} pack --policy ${WORK}/${STEM}.policy --config ${CONFIG}
  --out-bin ${WORK}/${STEM}.bin --out-cpp ${WORK}/${STEM}.cpp RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "mdptrack pack failed (${rc})")
endif()
foreach(f ${STEM}.bin ${STEM}.cpp ${STEM}.hpp)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/${f} ${GENERATED}/${f}
    RESULT_VARIABLE differs)
  if(NOT differs EQUAL 0)
    message(FATAL_ERROR "${f} regenerated from ${CONFIG} differs from the committed ${GENERATED}/${f}")
  endif()
  message(STATUS "${f}: byte-identical")
endforeach()
