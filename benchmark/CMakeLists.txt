# Measurements, never assertions (README "Benchmarks"). Real meshes come from
# QUADPART_DATA_DIR.
add_executable(bench_structure bench_structure.cpp)
target_link_libraries(bench_structure PRIVATE quadpart::quadpart)
target_compile_definitions(bench_structure PRIVATE QUADPART_DATA_DIR="${QUADPART_DATA_DIR}")
