# Progress: the CLI prints nothing on stderr when stderr is not a terminal (as here),
# and one updating line (carriage returns) when forced with QUADPART_PROGRESS=always,
# for a single mesh and for a collection.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${QP} partition ${MESH} --pipeline pf --out ${OUT}/quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT err STREQUAL "")
  message(FATAL_ERROR "redirected: exit ${rc}, stderr '${err}' (expected nothing)")
endif()
execute_process(COMMAND ${QP} partition ${MESH} ${MESH} --pipeline pf --out ${OUT}/quiet_collection --jobs 2
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT err STREQUAL "")
  message(FATAL_ERROR "redirected collection: exit ${rc}, stderr '${err}' (expected nothing)")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env QUADPART_PROGRESS=always ${QP} partition ${MESH} --pipeline pf
                --out ${OUT}/forced RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(FIND "${err}" "\r" cr)
string(FIND "${err}" "path_flipping" pf)
if(NOT rc EQUAL 0 OR cr EQUAL -1 OR pf EQUAL -1)
  message(FATAL_ERROR "forced progress: exit ${rc}, stderr '${err}' (expected an updating path_flipping line)")
endif()
string(FIND "${out}" "\r" cr_out)
if(NOT cr_out EQUAL -1)
  message(FATAL_ERROR "progress reached stdout: '${out}'")
endif()
file(SHA256 ${OUT}/quiet/patch_id.txt a)
file(SHA256 ${OUT}/forced/patch_id.txt b)
if(NOT a STREQUAL b)
  message(FATAL_ERROR "showing progress changed the result")
endif()
