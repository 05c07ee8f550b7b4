# Measurements, never assertions (README "Benchmarks"). Real meshes come from
# QUADPART_DATA_DIR.
add_executable(bench_structure bench_structure.cpp)
target_link_libraries(bench_structure PRIVATE quadpart::quadpart)


# Patch fitting (thesis 4.2.3): data points fitted per second.
add_executable(bench_fitting bench_fitting.cpp)
target_link_libraries(bench_fitting PRIVATE quadpart::quadpart)

# Motorcycle tracing and patch layout (issue "Motorcycle graphs").
add_executable(bench_tracing bench_tracing.cpp)
target_link_libraries(bench_tracing PRIVATE quadpart::quadpart)


# Motorcycle-graph enumeration (thesis 4.3.1): graphs per second with G_W, 2-thread speed-up.
find_package(Threads REQUIRED)
add_executable(bench_enumeration bench_enumeration.cpp)
target_link_libraries(bench_enumeration PRIVATE quadpart::quadpart Threads::Threads)

# The path-flipping pipeline per stage (issue "Path-flipping pipeline").
add_executable(bench_path_flipping bench_path_flipping.cpp)
target_link_libraries(bench_path_flipping PRIVATE quadpart::quadpart)


# Feature detection of the bi-monotone pipeline (thesis 3.4.1, 3.4.2, 3.6.2) per stage.
add_executable(bench_bimonotone_features bench_bimonotone_features.cpp)
target_link_libraries(bench_bimonotone_features PRIVATE quadpart::quadpart)


# PCI of the bi-monotone pipeline (thesis 3.6.1, 3.6.3) on real meshes.
add_executable(bench_bimonotone_pci bench_bimonotone_pci.cpp)
target_link_libraries(bench_bimonotone_pci PRIVATE quadpart::quadpart)


# Cut-and-merge enumeration (thesis 4.3.2, Table 4.1) per stage, against pf.
add_executable(bench_cut_and_merge bench_cut_and_merge.cpp)
target_link_libraries(bench_cut_and_merge PRIVATE quadpart::quadpart)

# Reading OFF/OBJ/PLY (issue "Hostile input and input at scale"): MB/s against CGAL's reader.
add_executable(bench_read bench_read.cpp)
target_link_libraries(bench_read PRIVATE quadpart::quadpart)

# The command-line tool's phases at scale (read, partition, write, peak memory) on a
# generated 10^6-face box, with the tool's own layout.json writer.
find_package(nlohmann_json 3 REQUIRED)
add_executable(bench_outputs_at_scale bench_outputs_at_scale.cpp)
target_link_libraries(bench_outputs_at_scale PRIVATE quadpart::quadpart nlohmann_json::nlohmann_json)


# Every benchmark knows the data folder, so that they share one precompiled header
# (QUADPART_FAST_BUILD; the same flags and definitions everywhere).
set(QUADPART_BENCHMARKS bench_structure bench_fitting bench_tracing bench_enumeration bench_path_flipping
    bench_bimonotone_features bench_bimonotone_pci bench_cut_and_merge bench_outputs_at_scale bench_read)
foreach(bench IN LISTS QUADPART_BENCHMARKS)
  target_compile_definitions(${bench} PRIVATE QUADPART_DATA_DIR="${QUADPART_DATA_DIR}")
  target_link_libraries(${bench} PRIVATE Threads::Threads)
endforeach()
if(QUADPART_FAST_BUILD)
  target_precompile_headers(bench_structure PRIVATE ${PROJECT_SOURCE_DIR}/cmake/precompiled.h)
  foreach(bench IN LISTS QUADPART_BENCHMARKS)
    if(NOT bench STREQUAL bench_structure)
      target_precompile_headers(${bench} REUSE_FROM bench_structure)
    endif()
  endforeach()
endif()
