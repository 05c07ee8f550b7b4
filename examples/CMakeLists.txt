find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The command-line tool: its own folder, one translation unit per command (they compile
# in parallel).
add_executable(quadpart_cli quadpart/main.cpp quadpart/cli_common.cpp quadpart/partition_command.cpp
               quadpart/bimonotone_command.cpp
               quadpart/input_mesh.cpp quadpart/collection_command.cpp quadpart/partition_setup.cpp)
set_target_properties(quadpart_cli PROPERTIES OUTPUT_NAME quadpart)
target_link_libraries(quadpart_cli PRIVATE quadpart::quadpart CLI11::CLI11 nlohmann_json::nlohmann_json)
# `--target quadpart` builds the tool and nothing else (README, quick start).
add_custom_target(quadpart)
add_dependencies(quadpart quadpart_cli)

# A minimal library example: validation and base complex on a CGAL Surface_mesh,
# results through the caller's property maps.
add_executable(example_base_complex example_base_complex.cpp)
target_link_libraries(example_base_complex PRIVATE quadpart::quadpart)

# Library examples (doc/manual.md, "Examples"), each built and run by CTest on a
# generated mesh: the three thesis pipelines on each mesh type, a custom pipeline,
# fitting and CAD export, and an enumeration visitor with progress and early stop.
find_package(OpenMesh QUIET CONFIG)  # the OpenMesh example only where OpenMesh is installed
set(QUADPART_EXAMPLES example_surface_mesh example_polyhedron example_custom_pipeline
    example_fit_export example_enumeration_visitor)
if(OpenMesh_FOUND)
  list(APPEND QUADPART_EXAMPLES example_openmesh)
endif()
foreach(example IN LISTS QUADPART_EXAMPLES)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE quadpart::quadpart)
endforeach()
if(OpenMesh_FOUND)
  target_link_libraries(example_openmesh PRIVATE OpenMeshCore)
endif()
# Examples are tests too: the same optimisation as the test programs (QUADPART_TEST_OPTIMISATION).
if(QUADPART_TEST_OPTIMISATION)
  foreach(example IN LISTS QUADPART_EXAMPLES example_base_complex)
    target_compile_options(${example} PRIVATE ${QUADPART_TEST_OPTIMISATION})
  endforeach()
endif()
# The library examples are built with the tests (`all`), which run them; without the tests
# (no test packages, or the sanitizer and fuzz build of .ci/fuzz) only on request.
if(NOT QUADPART_TESTS_READY)
  set_target_properties(${QUADPART_EXAMPLES} example_base_complex PROPERTIES EXCLUDE_FROM_ALL ON)
endif()
# One precompiled header for all example programs (QUADPART_FAST_BUILD; same flags).
if(QUADPART_FAST_BUILD)
  target_precompile_headers(example_base_complex PRIVATE ${PROJECT_SOURCE_DIR}/cmake/precompiled.h)
  foreach(example IN LISTS QUADPART_EXAMPLES)
    target_precompile_headers(${example} REUSE_FROM example_base_complex)
  endforeach()
endif()
if(QUADPART_TESTS_READY)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/example_output)
  foreach(example IN LISTS QUADPART_EXAMPLES example_base_complex)
    add_test(NAME ${example} COMMAND ${example})
  endforeach()
  set_tests_properties(example_fit_export PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/example_output)
endif()
