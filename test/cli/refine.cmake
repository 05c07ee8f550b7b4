# Quad-dominant input: a generated quad mesh with triangles and hexagons partitions
# validly with every pipeline after refine=linear and after refine=catmull_clark, with
# refined.obj, refined_faces.txt (one input face per refined face) and patch_id.txt per
# refined face; without refine the error names the option; a triangle mesh is refused
# pointing to a quad remesher.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
set(mesh ${OUT}/quad_dominant.obj)
execute_process(COMMAND ${QP} generate quad_dominant ${mesh} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "generate: exit ${rc}\n${out}\n${err}")
endif()
file(STRINGS ${mesh} faces REGEX "^f ")
list(LENGTH faces nfaces)
set(corners 0)
set(non_quads 0)
foreach(f IN LISTS faces)
  string(REGEX MATCHALL "[0-9]+" idx "${f}")
  list(LENGTH idx n)
  math(EXPR corners "${corners} + ${n}")
  if(NOT n EQUAL 4)
    math(EXPR non_quads "${non_quads} + 1")
  endif()
endforeach()
if(non_quads EQUAL 0)
  message(FATAL_ERROR "the generated mesh has no non-quad face")
endif()

execute_process(COMMAND ${QP} partition ${mesh} --pipeline pf --out ${OUT}/none
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(FIND "${err}" "refine=linear" pos)
if(NOT rc EQUAL 2 OR pos EQUAL -1)
  message(FATAL_ERROR "without refine: exit ${rc}, expected 2 naming refine=linear\n${err}")
endif()

foreach(mode ${MODE})  # MODE: linear or catmull_clark (one CTest test each)
  foreach(pipeline mcg emg sc pf enum bimonotone)
    set(dir ${OUT}/${mode}_${pipeline})
    execute_process(COMMAND ${QP} partition ${mesh} --pipeline ${pipeline} --set refine=${mode} --out ${dir}
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "${mode} ${pipeline}: exit ${rc}\n${out}\n${err}")
    endif()
    file(READ ${dir}/report.json r)
    string(JSON valid GET "${r}" valid)
    string(JSON method GET "${r}" refine method)
    string(JSON refined GET "${r}" refine refined_faces)
    string(JSON faces GET "${r}" input faces)
    string(JSON param GET "${r}" parameters refine)
    if(NOT valid OR NOT method STREQUAL mode OR NOT param STREQUAL mode OR NOT refined EQUAL corners
       OR NOT faces EQUAL corners)
      message(FATAL_ERROR "${mode} ${pipeline}: valid ${valid}, method ${method}, ${refined} refined faces, "
                          "input ${faces}, expected ${corners}")
    endif()
    file(STRINGS ${dir}/patch_id.txt ids)
    file(STRINGS ${dir}/refined_faces.txt origin)
    file(STRINGS ${dir}/refined.obj rf REGEX "^f ")
    list(LENGTH ids nids)
    list(LENGTH origin norigin)
    list(LENGTH rf nrf)
    if(NOT nids EQUAL corners OR NOT norigin EQUAL corners OR NOT nrf EQUAL corners)
      message(FATAL_ERROR "${mode} ${pipeline}: ${nids} patch ids, ${norigin} refined_faces lines, ${nrf} faces "
                          "in refined.obj, expected ${corners}")
    endif()
    list(GET origin 0 first)
    list(GET origin -1 last)
    math(EXPR lastface "${nfaces} - 1")
    if(NOT first EQUAL 0 OR NOT last EQUAL lastface)
      message(FATAL_ERROR "${mode} ${pipeline}: refined_faces.txt runs from ${first} to ${last}, not 0 to ${lastface}")
    endif()
  endforeach()
endforeach()

# A triangle mesh (an octahedron): refused with or without refine, pointing to a remesher.
file(WRITE ${OUT}/octahedron.off "OFF\n6 8 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n"
  "3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n")
foreach(mode none linear)
  execute_process(COMMAND ${QP} partition ${OUT}/octahedron.off --pipeline pf --set refine=${mode} --out ${OUT}/tri
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(FIND "${err}" "quad remesher" pos)
  if(NOT rc EQUAL 2 OR pos EQUAL -1)
    message(FATAL_ERROR "triangle mesh, refine=${mode}: exit ${rc}, expected 2 pointing to a quad remesher\n${err}")
  endif()
endforeach()
