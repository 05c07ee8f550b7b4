cmake_minimum_required(VERSION 3.16)
project(quadpart VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Feature-aware partitioning of quadrilateral meshes (header-only)")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(QUADPART_BUILD_EXAMPLES   "Build the command-line tool and examples" ON)
option(QUADPART_BUILD_TESTS      "Build the Boost.Test suites" ON)
# The benchmarks (README "Benchmarks") are measurements, not tests: off by default, so that
# the README's test command (and CI) does not spend minutes compiling them.
option(QUADPART_BUILD_BENCHMARKS "Build the benchmarks" OFF)
# Build time: the suites are compiled as a few large translation units (unity build)
# over one precompiled header of the CGAL, Boost, Eigen and OpenMesh headers they share;
# every CGAL translation unit otherwise spends 15-25 s parsing the same headers.
option(QUADPART_FAST_BUILD "Unity build and precompiled headers for tests, examples and benchmarks" ON)
option(QUADPART_FUZZ "Build the libFuzzer targets of test/fuzz (clang only; own build folder, .ci/fuzz)" OFF)
set(QUADPART_SANITIZE "" CACHE STRING
    "Sanitizers the tests, the command-line tool and the examples are built with, e.g. address;undefined")
set(QUADPART_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/meshes" CACHE PATH
    "Folder with the real quad meshes used by tests and benchmarks")

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

# CGAL is header-only since 5.0; it brings Boost and GMP/MPFR.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL 5.5 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS graph)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)  # the parallel enumerator uses std::thread

# The header-only library. Its target is `quadpart_library`, exported and aliased as
# `quadpart::quadpart`, so that the plain name `quadpart` can build the command-line
# tool (`cmake --build build --target quadpart`, the README's quick start).
add_library(quadpart_library INTERFACE)
set_target_properties(quadpart_library PROPERTIES EXPORT_NAME quadpart)
add_library(quadpart::quadpart ALIAS quadpart_library)
target_compile_features(quadpart_library INTERFACE cxx_std_17)
target_include_directories(quadpart_library INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(quadpart_library INTERFACE CGAL::CGAL Boost::graph Eigen3::Eigen Threads::Threads)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/quadpart DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS quadpart_library EXPORT quadpartTargets)
install(EXPORT quadpartTargets NAMESPACE quadpart::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/quadpart)
configure_package_config_file(cmake/quadpartConfig.cmake.in
  "${CMAKE_BINARY_DIR}/quadpartConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/quadpart)
write_basic_package_version_file("${CMAKE_BINARY_DIR}/quadpartConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES "${CMAKE_BINARY_DIR}/quadpartConfig.cmake"
              "${CMAKE_BINARY_DIR}/quadpartConfigVersion.cmake"
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/quadpart)
install(FILES LICENSE README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/quadpart)

# Sanitizer builds (g++ or clang): every target of this build, none of an installed
# package's consumers. A finding aborts the program, so that CTest sees it fail.
if(QUADPART_SANITIZE)
  list(JOIN QUADPART_SANITIZE "," QUADPART_SANITIZE_LIST)
  add_compile_options(-fsanitize=${QUADPART_SANITIZE_LIST} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${QUADPART_SANITIZE_LIST})
endif()

# The tests need Boost.Test and OpenMesh (`bash .ci/setup --tests`); without them the tool
# and its demo still build (the README's first command) and the tests are left out, saying
# so. Configuring again once they are installed brings the tests in.
set(QUADPART_TESTS_READY OFF)
if(QUADPART_BUILD_TESTS)
  find_package(boost_unit_test_framework 1.74 QUIET CONFIG)
  find_package(OpenMesh QUIET CONFIG)  # not CGAL's FindOpenMesh module
  if(boost_unit_test_framework_FOUND AND OpenMesh_FOUND)
    set(QUADPART_TESTS_READY ON)
  else()
    message(STATUS "quadpart: tests left out: Boost.Test or OpenMesh is missing "
                   "(`bash .ci/setup --tests` installs them; then configure again)")
  endif()
endif()
# Optimisation of the test and example programs (not of the command-line tool, which CTest
# runs as built for users): their run time is small and their compile time is what the
# README's test command waits for; -O1 halves the code generation of these CGAL
# translation units. Empty: the build type's flags.
set(QUADPART_TEST_OPTIMISATION "-O1" CACHE STRING
    "Optimisation flag of the test and example programs (empty: the build type's)")
if(QUADPART_TESTS_READY OR QUADPART_FUZZ)
  enable_testing()  # before examples/, whose programs CTest runs too
endif()
if(QUADPART_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(QUADPART_TESTS_READY)
  add_subdirectory(test)
endif()
# The command-line tool checked from outside (exit codes, messages, outputs): with the
# tests, and in the fuzz build, where the tool is built with the sanitizers (.ci/fuzz).
if(QUADPART_BUILD_EXAMPLES AND (QUADPART_TESTS_READY OR QUADPART_FUZZ))
  add_subdirectory(test/cli)
  add_subdirectory(test/hostile)
endif()
if(QUADPART_FUZZ)
  add_subdirectory(test/fuzz)
endif()
if(QUADPART_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
