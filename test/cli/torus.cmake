# A structured torus (no extraordinary vertex, no boundary) is a valid input: `check`
# accepts it and counts it, and every pipeline completes it into structured disks
# (exit 0, valid: true, report.json `completion` records the cut).
execute_process(COMMAND ${QP} generate ${SHAPE} ${OUT}.off RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "generate ${SHAPE}: exit ${rc}")
endif()
execute_process(COMMAND ${QP} check ${OUT}.off --json RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "check: exit ${rc}, expected 0\n${out}\n${err}")
endif()
string(JSON tori GET "${out}" structured_tori)
if(NOT tori EQUAL 1)
  message(FATAL_ERROR "check: structured_tori ${tori}, expected 1\n${out}")
endif()
foreach(pipeline mcg emg sc pf enum bimonotone)
  execute_process(COMMAND ${QP} partition ${OUT}.off --pipeline ${pipeline} --out ${OUT}_${pipeline}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${pipeline}: exit ${rc}, expected 0\n${out}\n${err}")
  endif()
  file(READ ${OUT}_${pipeline}/report.json report)
  string(JSON valid GET "${report}" valid)
  string(JSON closed GET "${report}" completion closed)
  string(JSON added GET "${report}" completion paths_added)
  # pf and enum: the generated torus is coarse enough that their feature curves (closed
  # loops around the tube, dihedral angles above ρ) cut it into disks before completion
  # is needed; the layout must be valid all the same.
  if(pipeline STREQUAL "pf" OR pipeline STREQUAL "enum")
    if(NOT valid)
      message(FATAL_ERROR "${pipeline}: valid ${valid}")
    endif()
  elseif(NOT valid OR NOT closed EQUAL 1 OR added LESS 2)
    message(FATAL_ERROR "${pipeline}: valid ${valid}, completion.closed ${closed}, paths_added ${added}")
  endif()
endforeach()
