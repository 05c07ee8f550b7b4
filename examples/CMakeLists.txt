find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(quadpart_cli quadpart.cpp)
set_target_properties(quadpart_cli PROPERTIES OUTPUT_NAME quadpart)
target_link_libraries(quadpart_cli PRIVATE quadpart::quadpart CLI11::CLI11 nlohmann_json::nlohmann_json)

# A minimal library example: validation and base complex on a CGAL Surface_mesh,
# results through the caller's property maps.
add_executable(example_base_complex example_base_complex.cpp)
target_link_libraries(example_base_complex PRIVATE quadpart::quadpart)
