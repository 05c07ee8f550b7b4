# Runs `partition` with the same arguments on MESH and on REFERENCE and requires exit 0
# from both and identical patch_id.txt files (a scaled copy partitions like the mesh).
foreach(which MESH REFERENCE)
  execute_process(COMMAND ${QP} partition ${${which}} ${ARGS} --out ${OUT}/${which}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${${which}}: exit ${rc}\nstdout: ${out}\nstderr: ${err}")
  endif()
endforeach()
file(READ ${OUT}/MESH/patch_id.txt a)
file(READ ${OUT}/REFERENCE/patch_id.txt b)
if(NOT a STREQUAL b)
  message(FATAL_ERROR "patch_id.txt of ${MESH} differs from that of ${REFERENCE}")
endif()
