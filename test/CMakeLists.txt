# Boost.Test and OpenMesh were found by the top-level CMakeLists.txt (QUADPART_TESTS_READY).

# One Boost.Test executable for the whole library: every CGAL translation unit costs
# 15 s or more to compile, so the suites share a binary and run as separate CTest
# tests (one per top-level suite).
file(GLOB_RECURSE QUADPART_TEST_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/mesh/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/geometry/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/structure/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/tracing/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/layout/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/fitting/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/enumeration/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/optimisation/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/cut/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/bimonotone/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/concepts/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/*.cpp)
add_executable(quadpart_tests test_main.cpp ${QUADPART_TEST_SOURCES})
target_link_libraries(quadpart_tests PRIVATE quadpart::quadpart Boost::unit_test_framework OpenMeshCore)
target_include_directories(quadpart_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
if(QUADPART_TEST_OPTIMISATION)
  target_compile_options(quadpart_tests PRIVATE ${QUADPART_TEST_OPTIMISATION})
endif()
target_compile_definitions(quadpart_tests PRIVATE BOOST_TEST_DYN_LINK
  QUADPART_DATA_DIR="${QUADPART_DATA_DIR}"
  QUADPART_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/output)

# Build time (QUADPART_FAST_BUILD): the suites are compiled as three large unity
# translation units over one precompiled header. Code generation dominates, and a template
# that several test files instantiate is generated once per translation unit, so few large
# units cost far less than one per file (names private to a test file must differ across
# all test files). The groups are balanced by compile time; test_main.cpp
# (BOOST_TEST_MODULE) and the OpenCASCADE test (its own include path) are compiled alone.
if(QUADPART_FAST_BUILD)
  set_target_properties(quadpart_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  set(group_pipeline pipeline layout concepts geometry io)
  set(group_bimonotone bimonotone fitting mesh structure)
  set(group_tracing cut enumeration optimisation tracing)
  foreach(source IN LISTS QUADPART_TEST_SOURCES)
    get_filename_component(folder "${source}" DIRECTORY)
    get_filename_component(folder "${folder}" NAME)
    set(group "")
    foreach(g pipeline bimonotone tracing)
      if(folder IN_LIST group_${g})
        set(group ${g})
      endif()
    endforeach()
    if(NOT group)
      message(FATAL_ERROR "test folder '${folder}' belongs to no unity group of test/CMakeLists.txt")
    endif()
    set_source_files_properties(${source} PROPERTIES UNITY_GROUP "tests_${group}")
  endforeach()
  target_precompile_headers(quadpart_tests PRIVATE
    ${PROJECT_SOURCE_DIR}/cmake/precompiled.h
    <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
    <CGAL/boost/graph/graph_traits_PolyMesh_ArrayKernelT.h>
    <boost/mpl/list.hpp>
    <boost/test/unit_test.hpp>)
  set_source_files_properties(test_main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON SKIP_UNITY_BUILD_INCLUSION ON)
endif()

# OpenCASCADE reads the exported IGES/STEP files back (test-only, optional; Debian
# libocct-data-exchange-dev). Its headers are used in test/fitting/test_cad_export.cpp,
# test/fitting/occt_brep_checks.h and the checker test/tools/occt_check.cpp only.
# The toolkits are linked by file: Debian's OCCT targets also name libtbb.so, which only
# libtbb-dev ships, although the shared libraries need the runtime library alone.
find_package(OpenCASCADE CONFIG QUIET)
if(OpenCASCADE_FOUND)
  message(STATUS "quadpart tests: OpenCASCADE ${OpenCASCADE_VERSION} checks the CAD export")
  # TKTopAlgo (BRepCheck, BRepGProp) and TKShHealing (free bounds) for the B-rep checks.
  set(QUADPART_OCCT_LIBRARIES "")
  foreach(toolkit TKIGES TKSTEP TKXSBase TKShHealing TKTopAlgo TKBRep TKG3d TKG2d TKMath TKernel)
    find_library(QUADPART_OCCT_${toolkit} ${toolkit} HINTS "${OpenCASCADE_LIBRARY_DIR}")
    if(NOT QUADPART_OCCT_${toolkit})
      message(FATAL_ERROR "OpenCASCADE found but its toolkit ${toolkit} is missing")
    endif()
    list(APPEND QUADPART_OCCT_LIBRARIES "${QUADPART_OCCT_${toolkit}}")
  endforeach()
  target_link_libraries(quadpart_tests PRIVATE ${QUADPART_OCCT_LIBRARIES})
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/fitting/test_cad_export.cpp PROPERTIES
    COMPILE_DEFINITIONS QUADPART_HAVE_OCCT COMPILE_OPTIONS "-isystem;${OpenCASCADE_INCLUDE_DIR}"
    SKIP_UNITY_BUILD_INCLUSION ON)
  # The checker of test/tools/cad_matrix.py and of the CLI's CAD tests: what OCCT reads from a file.
  find_package(nlohmann_json 3 REQUIRED)
  add_executable(quadpart_occt_check tools/occt_check.cpp)
  find_library(QUADPART_OCCT_TKMesh TKMesh HINTS "${OpenCASCADE_LIBRARY_DIR}")  # --tessellate only
  target_link_libraries(quadpart_occt_check PRIVATE quadpart::quadpart nlohmann_json::nlohmann_json ${QUADPART_OCCT_LIBRARIES}
                        "${QUADPART_OCCT_TKMesh}")
  target_include_directories(quadpart_occt_check PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_include_directories(quadpart_occt_check SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
elseif(DEFINED ENV{CI})
  message(FATAL_ERROR "CI must check the CAD export with OpenCASCADE: install libocct-data-exchange-dev (.ci/setup)")
else()
  message(STATUS "quadpart tests: OpenCASCADE not found, CAD export is checked for format only")
endif()

# Each top-level suite is its own CTest test.
set(QUADPART_TEST_SUITES mesh geometry structure io tracing layout layout_completion layout_completion_random fitting enumeration optimisation cut bimonotone concepts pipeline)
foreach(suite IN LISTS QUADPART_TEST_SUITES)
  add_test(NAME ${suite} COMMAND quadpart_tests --run_test=${suite} --log_level=message)
  if("address" IN_LIST QUADPART_SANITIZE)
    # OpenCASCADE (test-only) keeps singletons until exit: suppressed by its library names only.
    set_tests_properties(${suite} PROPERTIES ENVIRONMENT
      "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizer/lsan_opencascade.supp:print_suppressions=0")
  endif()
endforeach()
# A suite that a helper adds later must be listed here too: guard against forgetting.
add_test(NAME all_suites_listed COMMAND ${CMAKE_COMMAND}
  -DTEST_BINARY=$<TARGET_FILE:quadpart_tests> "-DSUITES=${QUADPART_TEST_SUITES}"
  -P ${CMAKE_CURRENT_SOURCE_DIR}/check_suites.cmake)

add_subdirectory(install_consumer)
