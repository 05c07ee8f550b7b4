# The command-line tool, checked from outside as the acceptance checks do.
set(QP $<TARGET_FILE:quadpart_cli>)
set(OUT ${CMAKE_CURRENT_BINARY_DIR})
file(WRITE ${OUT}/triangle.off "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0\n4 0 1 2 3\n3 1 4 2\n")

add_test(NAME cli_check_fandisk_json COMMAND ${CMAKE_COMMAND} -DQP=${QP}
  -DMESH=${QUADPART_DATA_DIR}/fandisk_pmp.off -P ${CMAKE_CURRENT_SOURCE_DIR}/check_json.cmake)
add_test(NAME cli_check_triangle_message COMMAND ${CMAKE_COMMAND} -DQP=${QP} -DMESH=${OUT}/triangle.off
  -DEXPECT_RC=2 -DEXPECT_TEXT=face\ 1 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME cli_check_missing COMMAND ${CMAKE_COMMAND} -DQP=${QP} -DMESH=${OUT}/no_such_file.off
  -DEXPECT_RC=2 -DEXPECT_TEXT=no_such_file.off -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME cli_partition_unknown_pipeline COMMAND ${CMAKE_COMMAND} -DQP=${QP} -DMESH=${QUADPART_DATA_DIR}/fandisk_pmp.off
  -DARGS=partition\;--pipeline\;nope\;--out\;${OUT}/p -DEXPECT_RC=2 -DEXPECT_TEXT=unknown\ pipeline
  -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME cli_partition_unknown_key COMMAND ${CMAKE_COMMAND} -DQP=${QP} -DMESH=${QUADPART_DATA_DIR}/fandisk_pmp.off
  -DARGS=partition\;--pipeline\;pf\;--set\;bogus=1\;--out\;${OUT}/p -DEXPECT_RC=2 -DEXPECT_TEXT=unknown\ parameter
  -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME cli_partition_bad_value COMMAND ${CMAKE_COMMAND} -DQP=${QP} -DMESH=${QUADPART_DATA_DIR}/fandisk_pmp.off
  -DARGS=partition\;--pipeline\;pf\;--set\;alpha=abc\;--out\;${OUT}/p -DEXPECT_RC=2 -DEXPECT_TEXT=bad\ value
  -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
# A MESH after --set key=value is a mesh, not a second value of --set.
add_test(NAME cli_partition_mesh_after_set COMMAND ${CMAKE_COMMAND} -DQP=${QP} -DMESH=
  -DARGS=partition\;--pipeline\;mcg\;--set\;feature_angle=30\;${QUADPART_DATA_DIR}/fandisk_pmp.off\;--out\;${OUT}/mesh_after_set
  -DEXPECT_RC=0 -DEXPECT_TEXT=fandisk_pmp.off:\ pipeline\ mcg -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
# The manual's parameter table is generated from the bindings (quadpart parameters --markdown).
add_test(NAME cli_parameter_table COMMAND ${CMAKE_COMMAND} -DQP=${QP} -DMANUAL=${PROJECT_SOURCE_DIR}/doc/manual.md
  -P ${CMAKE_CURRENT_SOURCE_DIR}/parameter_table.cmake)
add_test(NAME cli_partition_help_lists_keys COMMAND ${CMAKE_COMMAND} -DQP=${QP} -DMESH=${QUADPART_DATA_DIR}/fandisk_pmp.off
  -DARGS=partition\;--help -DEXPECT_RC=0 -DEXPECT_TEXT=chi\ [bits]\ 20
  -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME cli_demo COMMAND ${CMAKE_COMMAND} -DQP=${QP} -DOUT=${OUT}/demo -P ${CMAKE_CURRENT_SOURCE_DIR}/demo.cmake)

# partition on a real mesh: outputs, report.json keys, determinism (two runs).
foreach(pipeline mcg emg sc pf)
  add_test(NAME cli_partition_${pipeline} COMMAND ${CMAKE_COMMAND} -DQP=${QP} -DPIPELINE=${pipeline}
    -DMESH=${QUADPART_DATA_DIR}/fandisk_pmp.off -DOUT=${OUT}/partition_${pipeline}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/partition.cmake)
endforeach()
add_test(NAME cli_partition_torus COMMAND ${CMAKE_COMMAND} -DQP=${QP} -DSHAPE=torus -DOUT=${OUT}/torus
  -P ${CMAKE_CURRENT_SOURCE_DIR}/torus.cmake)
# bimonotone (thesis ch. 3) with trimmed least-squares surfaces, on a real mesh.
add_test(NAME cli_partition_bimonotone COMMAND ${CMAKE_COMMAND} -DQP=${QP}
  -DMESH=${QUADPART_DATA_DIR}/fandisk_pmp.off -DOUT=${OUT}/bimonotone -P ${CMAKE_CURRENT_SOURCE_DIR}/bimonotone.cmake)
add_test(NAME cli_partition_bimonotone_key_of_other_pipeline COMMAND ${CMAKE_COMMAND} -DQP=${QP}
  -DMESH=${QUADPART_DATA_DIR}/fandisk_pmp.off
  -DARGS=partition\;--pipeline\;bimonotone\;--set\;gamma=0.1\;--out\;${OUT}/p -DEXPECT_RC=2 -DEXPECT_TEXT=no\ effect
  -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
foreach(method interpolate approximate)
  add_test(NAME cli_partition_fit_${method} COMMAND ${CMAKE_COMMAND} -DQP=${QP} -DMETHOD=${method}
    -DMESH=${QUADPART_DATA_DIR}/fandisk_pmp.off -DOUT=${OUT}/fit_${method} -P ${CMAKE_CURRENT_SOURCE_DIR}/fit.cmake)
endforeach()
# g1 (tangent continuity, fit=approximate only): an error where it does not apply, naming the key.
add_test(NAME cli_partition_g1_interpolate_is_an_error COMMAND ${CMAKE_COMMAND} -DQP=${QP}
  -DMESH=${QUADPART_DATA_DIR}/fandisk_pmp.off
  -DARGS=partition\;--pipeline\;mcg\;--fit\;--set\;g1=true\;--out\;${OUT}/p -DEXPECT_RC=2 -DEXPECT_TEXT=g1
  -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME cli_partition_g1_bimonotone_is_an_error COMMAND ${CMAKE_COMMAND} -DQP=${QP}
  -DMESH=${QUADPART_DATA_DIR}/fandisk_pmp.off
  -DARGS=partition\;--pipeline\;bimonotone\;--fit\;--set\;g1=true\;--out\;${OUT}/p -DEXPECT_RC=2
  -DEXPECT_TEXT=parameter\ 'g1'\ has\ no\ effect -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME cli_partition_g1_report COMMAND ${CMAKE_COMMAND} -DQP=${QP} -DMESH=${QUADPART_DATA_DIR}/fandisk_pmp.off
  -DARGS=partition\;--pipeline\;mcg\;--fit\;--set\;fit=approximate\;--set\;g1=true\;--out\;${OUT}/g1
  -DEXPECT_RC=0 -DEXPECT_TEXT=B-spline\ surfaces\ (approximate) -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME cli_partition_key_of_other_pipeline COMMAND ${CMAKE_COMMAND} -DQP=${QP} -DMESH=${QUADPART_DATA_DIR}/fandisk_pmp.off
  -DARGS=partition\;--pipeline\;mcg\;--set\;gamma=0.1\;--out\;${OUT}/p -DEXPECT_RC=2 -DEXPECT_TEXT=no\ effect
  -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)

# The CAD files as one B-rep, read by OpenCASCADE (test/tools/occt_check.cpp) on closed
# meshes with and without T-junctions and on an open one; the full pipeline x mesh
# matrix is test/tools/cad_matrix.py.
if(TARGET quadpart_occt_check)
  foreach(run chair.obj:mcg:approximate chair.obj:emg:interpolate fandisk_pmp.off:pf:interpolate
              fandisk_pmp.off:enum:approximate drillhole.off:sc:interpolate halftunnel.off:pf:interpolate)
    string(REPLACE ":" ";" parts ${run})
    list(GET parts 0 mesh)
    list(GET parts 1 pipeline)
    list(GET parts 2 method)
    string(REGEX REPLACE "\\..*" "" stem ${mesh})
    add_test(NAME cli_cad_brep_${stem}_${pipeline}_${method} COMMAND ${CMAKE_COMMAND} -DQP=${QP}
      -DCHECK=$<TARGET_FILE:quadpart_occt_check> -DMESH=${QUADPART_DATA_DIR}/${mesh} -DPIPELINE=${pipeline}
      -DMETHOD=${method} -DOUT=${OUT}/cad_${stem}_${pipeline}_${method} -P ${CMAKE_CURRENT_SOURCE_DIR}/cad_brep.cmake)
    if("address" IN_LIST QUADPART_SANITIZE)  # OCCT's exit-time singletons, as for the suites
      set_tests_properties(cli_cad_brep_${stem}_${pipeline}_${method} PROPERTIES ENVIRONMENT
        "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/test/sanitizer/lsan_opencascade.supp:print_suppressions=0")
    endif()
  endforeach()
endif()

# bimonotone --fit (cad=brep): one trimmed B-rep shell per component, strictly on a
# generated box (planar partitions: exact fits, no gap), relaxed on a shared curved mesh
# (tolerances = the measured gaps; see cad_brep.cmake).
if(TARGET quadpart_occt_check)
  add_test(NAME cli_cad_brep_gen_box_bimonotone COMMAND ${CMAKE_COMMAND} -DQP=${QP}
    -DCHECK=$<TARGET_FILE:quadpart_occt_check> -DGENERATE=gen_box -DPIPELINE=bimonotone
    -DOUT=${OUT}/cad_gen_box_bimonotone -P ${CMAKE_CURRENT_SOURCE_DIR}/cad_brep.cmake)
  add_test(NAME cli_cad_brep_3holes_bimonotone COMMAND ${CMAKE_COMMAND} -DQP=${QP}
    -DCHECK=$<TARGET_FILE:quadpart_occt_check> -DMESH=${QUADPART_DATA_DIR}/3holes.obj -DPIPELINE=bimonotone
    -DRELAXED=ON -DOUT=${OUT}/cad_3holes_bimonotone -P ${CMAKE_CURRENT_SOURCE_DIR}/cad_brep.cmake)
  if("address" IN_LIST QUADPART_SANITIZE)
    set_tests_properties(cli_cad_brep_gen_box_bimonotone cli_cad_brep_3holes_bimonotone PROPERTIES ENVIRONMENT
      "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/test/sanitizer/lsan_opencascade.supp:print_suppressions=0")
  endif()
endif()

# enum: cut-and-merge enumeration (4.3) on generated meshes; limits fall back to pf, honestly reported.
add_test(NAME cli_partition_enum_box COMMAND ${CMAKE_COMMAND} -DQP=${QP} -DOUT=${OUT}/enum_box
  -P ${CMAKE_CURRENT_SOURCE_DIR}/enum.cmake)

# pf: stage names and costs never rising, the MCG reference, random search reproducible,
# user feature edges read from a file (and a bad file named).
add_test(NAME cli_partition_pf_stages COMMAND ${CMAKE_COMMAND} -DQP=${QP}
  -DMESH=${QUADPART_DATA_DIR}/fandisk_pmp.off -DOUT=${OUT}/pf -P ${CMAKE_CURRENT_SOURCE_DIR}/pf.cmake)
file(WRITE ${OUT}/bad_features.txt "0 1\n2 x\n")
add_test(NAME cli_partition_pf_bad_features COMMAND ${CMAKE_COMMAND} -DQP=${QP} -DMESH=${QUADPART_DATA_DIR}/fandisk_pmp.off
  -DARGS=partition\;--pipeline\;pf\;--set\;features=${OUT}/bad_features.txt\;--out\;${OUT}/p -DEXPECT_RC=2
  -DEXPECT_TEXT=line\ 2 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)

# Quad-dominant input (refine=linear / catmull_clark) with every pipeline; triangle meshes refused.
# One test per refinement, so that CTest runs them side by side.
foreach(mode linear catmull_clark)
  add_test(NAME cli_partition_refine_${mode} COMMAND ${CMAKE_COMMAND} -DQP=${QP} -DOUT=${OUT}/refine_${mode}
    -DMODE=${mode} -P ${CMAKE_CURRENT_SOURCE_DIR}/refine.cmake)
endforeach()
# Collections: several meshes, --jobs, summaries, a bad file among them.
add_test(NAME cli_partition_collection COMMAND ${CMAKE_COMMAND} -DQP=${QP} -DOUT=${OUT}/collection
  -P ${CMAKE_CURRENT_SOURCE_DIR}/collection.cmake)
# Progress: nothing when redirected, an updating line when forced.
add_test(NAME cli_partition_progress COMMAND ${CMAKE_COMMAND} -DQP=${QP} -DMESH=${QUADPART_DATA_DIR}/fandisk_pmp.off
  -DOUT=${OUT}/progress -P ${CMAKE_CURRENT_SOURCE_DIR}/progress.cmake)
# Regressions of issue 15 (test/regressions/): coordinates whose squares overflow or
# underflow are valid input, handled by scaling internally; never a signal.
set(REG ${PROJECT_SOURCE_DIR}/test/regressions)
foreach(pipeline mcg emg sc pf enum bimonotone)
  foreach(mesh quad_1e308 quad_pm1e308)
    add_test(NAME cli_regression_${mesh}_${pipeline}_fit COMMAND ${CMAKE_COMMAND} -DQP=${QP} -DMESH=${REG}/${mesh}.off
      -DARGS=partition\;--pipeline\;${pipeline}\;--fit\;--out\;${OUT}/reg_${mesh}_${pipeline} -DEXPECT_RC=0
      -DEXPECT_TEXT=valid -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
  endforeach()
  foreach(scale 2e1000 2e-1000)
    add_test(NAME cli_regression_lshape_scaled_${scale}_${pipeline} COMMAND ${CMAKE_COMMAND} -DQP=${QP}
      -DMESH=${REG}/lshape_scaled_${scale}.off -DREFERENCE=${REG}/lshape.off -DOUT=${OUT}/reg_lshape_${scale}_${pipeline}
      -DARGS=--pipeline\;${pipeline}\;--fit -P ${CMAKE_CURRENT_SOURCE_DIR}/same_patches.cmake)
  endforeach()
endforeach()
# Found by fuzz_pipelines: sliver triangles of the scaled mesh made CGAL's closest point NaN.
foreach(pipeline emg pf)
  add_test(NAME cli_regression_box_sliver_triangles_${pipeline}_fit COMMAND ${CMAKE_COMMAND} -DQP=${QP}
    -DMESH=${REG}/box_sliver_triangles.off -DEXPECT_RC=0 -DEXPECT_TEXT=B-spline\ surfaces
    -DARGS=partition\;--pipeline\;${pipeline}\;--fit\;--out\;${OUT}/reg_sliver_${pipeline}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
endforeach()
add_test(NAME cli_regression_quad_1e308_not_zero_area COMMAND ${CMAKE_COMMAND} -DQP=${QP} -DMESH=${REG}/quad_1e308.off
  -DARGS=check\;--json -DEXPECT_RC=0 -DEXPECT_TEXT=\"degenerate_faces\":\ 0 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME cli_regression_feature_index_beyond_32_bits COMMAND ${CMAKE_COMMAND} -DQP=${QP}
  -DMESH=${REG}/lshape.off -DEXPECT_RC=2 -DEXPECT_TEXT=line\ 2:\ vertex\ index\ 4294967296\ is\ out\ of\ range
  -DARGS=partition\;--pipeline\;pf\;--set\;features=${REG}/feature_index_beyond_32_bits.txt\;--out\;${OUT}/p
  -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME cli_regression_feature_file_is_a_directory COMMAND ${CMAKE_COMMAND} -DQP=${QP}
  -DMESH=${REG}/lshape.off -DEXPECT_RC=2 -DEXPECT_TEXT=is\ a\ directory
  -DARGS=partition\;--pipeline\;pf\;--set\;features=${REG}\;--out\;${OUT}/p
  -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME cli_regression_non_utf8_paths COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/non_utf8_paths.sh ${QP}
  ${REG}/lshape.off ${OUT})
