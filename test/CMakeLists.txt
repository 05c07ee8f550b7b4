find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)
find_package(OpenMesh REQUIRED CONFIG)  # not CGAL's FindOpenMesh module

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
target_compile_definitions(quadpart_tests PRIVATE BOOST_TEST_DYN_LINK
  QUADPART_DATA_DIR="${QUADPART_DATA_DIR}"
  QUADPART_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/output)

# OpenCASCADE reads the exported IGES/STEP files back (test-only, optional; Debian
# libocct-data-exchange-dev). Its headers are used in test/fitting/test_cad_export.cpp only.
# The toolkits are linked by file: Debian's OCCT targets also name libtbb.so, which only
# libtbb-dev ships, although the shared libraries need the runtime library alone.
find_package(OpenCASCADE CONFIG QUIET)
if(OpenCASCADE_FOUND)
  message(STATUS "quadpart tests: OpenCASCADE ${OpenCASCADE_VERSION} checks the CAD export")
  foreach(toolkit TKIGES TKSTEP TKXSBase TKBRep TKG3d TKMath TKernel)
    find_library(QUADPART_OCCT_${toolkit} ${toolkit} HINTS "${OpenCASCADE_LIBRARY_DIR}")
    if(NOT QUADPART_OCCT_${toolkit})
      message(FATAL_ERROR "OpenCASCADE found but its toolkit ${toolkit} is missing")
    endif()
    target_link_libraries(quadpart_tests PRIVATE "${QUADPART_OCCT_${toolkit}}")
  endforeach()
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/fitting/test_cad_export.cpp PROPERTIES
    COMPILE_DEFINITIONS QUADPART_HAVE_OCCT COMPILE_OPTIONS "-isystem;${OpenCASCADE_INCLUDE_DIR}")
elseif(DEFINED ENV{CI})
  message(FATAL_ERROR "CI must check the CAD export with OpenCASCADE: install libocct-data-exchange-dev (.ci/setup)")
else()
  message(STATUS "quadpart tests: OpenCASCADE not found, CAD export is checked for format only")
endif()

# Each top-level suite is its own CTest test.
set(QUADPART_TEST_SUITES mesh geometry structure io tracing layout fitting enumeration optimisation cut bimonotone concepts pipeline)
foreach(suite IN LISTS QUADPART_TEST_SUITES)
  add_test(NAME ${suite} COMMAND quadpart_tests --run_test=${suite} --log_level=message)
endforeach()
# A suite that a helper adds later must be listed here too: guard against forgetting.
add_test(NAME all_suites_listed COMMAND ${CMAKE_COMMAND}
  -DTEST_BINARY=$<TARGET_FILE:quadpart_tests> "-DSUITES=${QUADPART_TEST_SUITES}"
  -P ${CMAKE_CURRENT_SOURCE_DIR}/check_suites.cmake)

if(QUADPART_BUILD_EXAMPLES)
  add_subdirectory(cli)
  add_subdirectory(hostile)
endif()
add_subdirectory(install_consumer)
