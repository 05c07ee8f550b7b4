# Measurements, never assertions (README "Benchmarks"). Real meshes come from
# QUADPART_DATA_DIR.
add_executable(bench_structure bench_structure.cpp)
target_link_libraries(bench_structure PRIVATE quadpart::quadpart)
target_compile_definitions(bench_structure PRIVATE QUADPART_DATA_DIR="${QUADPART_DATA_DIR}")

# Patch fitting (thesis 4.2.3): data points fitted per second.
add_executable(bench_fitting bench_fitting.cpp)
target_link_libraries(bench_fitting PRIVATE quadpart::quadpart)

# Motorcycle tracing and patch layout (issue "Motorcycle graphs").
add_executable(bench_tracing bench_tracing.cpp)
target_link_libraries(bench_tracing PRIVATE quadpart::quadpart)
target_compile_definitions(bench_tracing PRIVATE QUADPART_DATA_DIR="${QUADPART_DATA_DIR}")

# Motorcycle-graph enumeration (thesis 4.3.1): graphs per second with G_W, 2-thread speed-up.
find_package(Threads REQUIRED)
add_executable(bench_enumeration bench_enumeration.cpp)
target_link_libraries(bench_enumeration PRIVATE quadpart::quadpart Threads::Threads)

# The path-flipping pipeline per stage (issue "Path-flipping pipeline").
add_executable(bench_path_flipping bench_path_flipping.cpp)
target_link_libraries(bench_path_flipping PRIVATE quadpart::quadpart)
target_compile_definitions(bench_path_flipping PRIVATE QUADPART_DATA_DIR="${QUADPART_DATA_DIR}")
