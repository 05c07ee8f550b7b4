# quadpart partition --fit: surfaces.step and surfaces.igs read by OpenCASCADE without
# sewing (quadpart_occt_check with the run's report.json): one valid solid per closed
# component, no free edge on closed meshes, the mesh boundary as free edges on open ones,
# tolerances and volume (see test/tools/occt_check.cpp for the bounds).
# METHOD empty: no --set fit (bimonotone). GENERATE: the mesh is that generated one
# (quadpart_occt_check --generate). RELAXED: quadpart_occt_check --relaxed (bimonotone on
# curved meshes, whose least-squares trimmed faces leave gaps along their shared edges).
file(REMOVE_RECURSE ${OUT})
if(GENERATE)
  file(MAKE_DIRECTORY ${OUT}_gen)
  execute_process(COMMAND ${CHECK} --generate ${OUT}_gen RESULT_VARIABLE rc)
  set(MESH ${OUT}_gen/${GENERATE}.off)
endif()
set(fit_args)
if(METHOD)
  set(fit_args --set fit=${METHOD})
endif()
if(PIPELINE STREQUAL "bimonotone")
  list(APPEND fit_args --set cad=brep)  # the trimmed B-rep (not the default, doc/manual.md)
endif()
execute_process(COMMAND ${QP} partition ${MESH} --pipeline ${PIPELINE} --fit ${fit_args} --out ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "partition: exit ${rc}\n${out}\n${err}")
endif()
set(relaxed)
if(RELAXED)
  set(relaxed --relaxed)
endif()
foreach(f surfaces.step surfaces.igs)
  execute_process(COMMAND ${CHECK} ${OUT}/${f} ${MESH} ${OUT}/report.json ${relaxed}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${f}: ${out}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${f}: exit ${rc}\n${out}\n${err}")
  endif()
endforeach()
