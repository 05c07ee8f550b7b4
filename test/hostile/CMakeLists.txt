# Hostile and borderline input files, each run through the command-line tool by CTest
# with its expected exit code and a fragment of the expected message
# (doc/command_line.md, "Exit codes"). Every test has a 10 s timeout: a hang fails.
#
# hostile_case(NAME FILE RC TEXT [ARGS...]): runs `quadpart check FILE` or, with ARGS,
# `quadpart ARGS[0] FILE ARGS[1..]`. FILE is a file of this folder, an absolute path or
# (for generate) a shape name.
set(QP $<TARGET_FILE:quadpart_cli>)
set(HOSTILE_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${HOSTILE_OUT})
function(hostile_case name file rc text)
  if(NOT IS_ABSOLUTE "${file}" AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${file})
    set(file ${CMAKE_CURRENT_SOURCE_DIR}/${file})
  endif()
  string(REPLACE ";" "|" args "${ARGN}")
  add_test(NAME hostile_${name} COMMAND ${CMAKE_COMMAND} -DQP=${QP} "-DMESH=${file}" "-DARGS=${args}"
    -DEXPECT_RC=${rc} "-DEXPECT_TEXT=${text}" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_case.cmake)
  set_tests_properties(hostile_${name} PROPERTIES TIMEOUT 10)
endfunction()

# Every error class of the input contract.
hostile_case(non_quad_check non_quad.off 2 "face 2 has 3 vertices, not 4")
hostile_case(non_quad_partition non_quad.off 2 "line 12: face 2 has 3 vertices, not 4 (quadpart partitions pure quad meshes; `--set refine=linear`"
  partition --pipeline mcg --out ${HOSTILE_OUT}/non_quad)
hostile_case(non_manifold_edge non_manifold_edge.off 2 "edge (0, 1) is shared by 3 faces (non-manifold edge)")
hostile_case(non_manifold_vertex non_manifold_vertex.off 2 "vertex 0")
hostile_case(moebius_non_orientable moebius.off 2 "not orientable")
hostile_case(inconsistent_orientation inconsistent_orientation.off 2 "inconsistent orientation")
hostile_case(nan nan.off 2 "line 5: vertex 2 has a non-finite coordinate")
hostile_case(inf inf.obj 2 "line 2: vertex 1 has a non-finite coordinate")
hostile_case(empty empty.off 2 "is empty")
hostile_case(blanks_only blanks_only.obj 2 "is empty")
hostile_case(no_faces no_faces.off 2 "holds no face")
hostile_case(missing ${HOSTILE_OUT}/no_such_file.off 2 "no_such_file.off")
hostile_case(directory ${CMAKE_CURRENT_SOURCE_DIR} 2 "is a directory")
# Unreadable: a path whose reads fail (as root, permissions do not stop reading).
file(CREATE_LINK /proc/self/mem ${HOSTILE_OUT}/unreadable.off SYMBOLIC)
hostile_case(unreadable ${HOSTILE_OUT}/unreadable.off 2 "cannot read")

# Lying counts: short, huge (refused at once, before allocating), negative.
hostile_case(short_count short_count.off 2 "expected face 0 of 1, found the end of the file")
hostile_case(huge_count huge_count.off 2 "line 2: declares 2147483647 vertices")
hostile_case(huge_count_ply huge_count.ply 2 "line 3: element 'vertex' count 4000000000")
hostile_case(negative_count negative_count.off 2 "line 2: negative face count -1")
hostile_case(huge_face_degree_check huge_degree.off 2 "line 7: face 0 declares 2147483647 vertices, more than the rest of the file")
hostile_case(huge_face_degree_partition huge_degree.off 2 "line 7: face 0 has 2147483647 vertices, not 4"
  partition --pipeline pf --out ${HOSTILE_OUT}/huge_degree)
hostile_case(truncated_binary_ply truncated_binary.ply 2 "byte 217: the file ends inside element 'face' 0: its list of 4 values needs 16 bytes, 8 are left (truncated binary PLY)")

# Bad indices.
hostile_case(index_out_of_range index_out_of_range.off 2 "line 7: face 0 refers to vertex 9, but the file has 4 vertices")
hostile_case(index_negative index_negative.off 2 "line 7: face 0 refers to vertex -2")
hostile_case(index_zero_obj index_zero.obj 2 "line 5: face 0: vertex index 0 (OBJ indices start at 1)")
hostile_case(index_relative_obj index_relative_too_far.obj 2 "line 5: face 0: relative vertex index -5")
hostile_case(index_out_of_range_obj index_out_of_range.obj 2 "line 5: face 0 refers to vertex 5, but the file has 4 vertices")

# Bytes that careless tools write: NUL padding at the end is accepted, inside it is named.
hostile_case(trailing_nul trailing_nul.obj 0 "valid input            yes")
hostile_case(nul_inside nul_inside.obj 2 "line 3: expected an OBJ statement")
hostile_case(crlf_off crlf.off 0 "valid input            yes")
hostile_case(crlf_obj crlf.obj 0 "valid input            yes")
hostile_case(coff_colours coff_face_colours.off 0 "valid input            yes")
hostile_case(big_endian_ply big_endian_extra_properties.ply 0 "valid input            yes")
hostile_case(huge_coordinates huge_coordinates.off 0 "valid input            yes")
hostile_case(tiny_coordinates tiny_coordinates.off 0 "valid input            yes")

# Not errors.
hostile_case(zero_area_faces zero_area_faces.off 0 "zero-area faces        1")
hostile_case(two_components two_components.off 0 "components             2")
hostile_case(valence_40 valence_40.off 0 "valence 40:1")
add_test(NAME hostile_torus_generate COMMAND ${QP} generate torus ${HOSTILE_OUT}/torus.off)
hostile_case(torus_check ${HOSTILE_OUT}/torus.off 0 "valid input            yes")
set_tests_properties(hostile_torus_check PROPERTIES DEPENDS hostile_torus_generate)

# Unusable output locations: exit 2 with the reason, before any work.
file(WRITE ${HOSTILE_OUT}/a_file "not a folder\n")
hostile_case(out_is_a_file grid.off 2 "unusable output location: '${HOSTILE_OUT}/a_file' exists and is not a folder"
  partition --pipeline mcg --out ${HOSTILE_OUT}/a_file)
hostile_case(out_under_a_file grid.off 2 "unusable output location: cannot create output folder '${HOSTILE_OUT}/a_file/sub': '${HOSTILE_OUT}/a_file' is a file"
  partition --pipeline mcg --out ${HOSTILE_OUT}/a_file/sub)
hostile_case(out_unwritable grid.off 2 "unusable output location: cannot create output folder '/proc/quadpart_out'"
  partition --pipeline mcg --out /proc/quadpart_out)
hostile_case(base_complex_out_is_a_file grid.off 2 "unusable output location"
  base-complex --out ${HOSTILE_OUT}/a_file)
hostile_case(generate_into_a_folder box 2 "unusable output location: '${HOSTILE_OUT}' is a folder, not a file"
  generate ${HOSTILE_OUT})
hostile_case(generate_under_a_file box 2 "unusable output location: cannot write '${HOSTILE_OUT}/a_file/box.off': '${HOSTILE_OUT}/a_file' is a file"
  generate ${HOSTILE_OUT}/a_file/box.off)
hostile_case(partition_ok grid.off 0 "pipeline mcg" partition --pipeline mcg --out ${HOSTILE_OUT}/grid_mcg)
