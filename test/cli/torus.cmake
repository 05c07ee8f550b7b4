# A structured torus cannot be partitioned: exit 2 with a reason.
execute_process(COMMAND ${QP} generate ${SHAPE} ${OUT}.off RESULT_VARIABLE rc)
execute_process(COMMAND ${QP} partition ${OUT}.off --pipeline mcg --out ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "exit ${rc}, expected 2\n${out}\n${err}")
endif()
string(FIND "${err}" "torus" pos)
if(pos EQUAL -1)
  message(FATAL_ERROR "the message does not say why: ${err}")
endif()
