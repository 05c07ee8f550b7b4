# quadpart partition --fit: surfaces.step and surfaces.igs read by OpenCASCADE without
# sewing (quadpart_occt_check with the run's report.json): one valid solid per closed
# component, no free edge on closed meshes, the mesh boundary as free edges on open ones,
# tolerances and volume (see test/tools/occt_check.cpp for the bounds).
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${QP} partition ${MESH} --pipeline ${PIPELINE} --fit --set fit=${METHOD} --out ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "partition: exit ${rc}\n${out}\n${err}")
endif()
foreach(f surfaces.step surfaces.igs)
  execute_process(COMMAND ${CHECK} ${OUT}/${f} ${MESH} ${OUT}/report.json
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${f}: ${out}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${f}: exit ${rc}\n${out}\n${err}")
  endif()
endforeach()
