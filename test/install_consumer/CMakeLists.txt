# Installs quadpart into a folder of the build tree, then configures, builds and runs
# a separate tiny project that finds it with find_package(quadpart).
set(PREFIX ${CMAKE_CURRENT_BINARY_DIR}/prefix)
add_test(NAME install_tree
  COMMAND ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --prefix ${PREFIX})
add_test(NAME find_package_consumer
  COMMAND ${CMAKE_CTEST_COMMAND}
    --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/project ${CMAKE_CURRENT_BINARY_DIR}/project
    --build-generator ${CMAKE_GENERATOR}
    --build-options -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_BUILD_TYPE=Release
    --test-command consumer)
set_tests_properties(find_package_consumer PROPERTIES DEPENDS install_tree)
