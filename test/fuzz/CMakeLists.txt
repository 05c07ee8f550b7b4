# libFuzzer targets (test/fuzz/README.md), built with -DQUADPART_FUZZ=ON by clang in a
# build folder of their own (.ci/fuzz):
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 -DQUADPART_FUZZ=ON \
#         -DQUADPART_BUILD_TESTS=OFF -DQUADPART_BUILD_BENCHMARKS=OFF
# .ci/fuzz also builds the command-line tool there with ASan and UBSan
# (QUADPART_SANITIZE) and runs the CLI and hostile-file tests with it.
# CTest replays each seed corpus and the regression inputs (fuzz_replay_<target>).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "QUADPART_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
endif()
find_package(nlohmann_json 3 REQUIRED)  # the command-line tool's report helpers (fuzz_parameters)

set(QUADPART_FUZZ_TARGETS read_mesh pipelines feature_edges parameters)
set(QUADPART_FUZZ_SANITIZERS -fsanitize=fuzzer,address,undefined)
# -O1 for fuzzing campaigns; .ci/fuzz, which only replays and fuzzes 20 s, builds at -O0
# (a third of the compile time).
set(QUADPART_FUZZ_OPTIMISATION "-O1" CACHE STRING "Optimisation flag of the fuzz targets")
foreach(target IN LISTS QUADPART_FUZZ_TARGETS)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE quadpart::quadpart)
  # Line tables whatever the build type: sanitizer reports with lines, at a fraction of
  # the compile time of full debug information.
  target_compile_options(fuzz_${target} PRIVATE ${QUADPART_FUZZ_SANITIZERS} -fno-sanitize-recover=undefined
                         -fno-omit-frame-pointer ${QUADPART_FUZZ_OPTIMISATION} -gline-tables-only)
  target_link_options(fuzz_${target} PRIVATE ${QUADPART_FUZZ_SANITIZERS})
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
  endif()
  # -runs=0: run every input of the folders once, then stop.
  add_test(NAME fuzz_replay_${target} COMMAND fuzz_${target} -runs=0 -timeout=10 -rss_limit_mb=2048 ${inputs})
endforeach()
# report.json `parameters` as the command-line tool writes it.
target_sources(fuzz_parameters PRIVATE ${PROJECT_SOURCE_DIR}/examples/quadpart/cli_common.cpp
               ${PROJECT_SOURCE_DIR}/examples/quadpart/partition_setup.cpp)
target_include_directories(fuzz_parameters PRIVATE ${PROJECT_SOURCE_DIR}/examples/quadpart)
target_link_libraries(fuzz_parameters PRIVATE nlohmann_json::nlohmann_json)
