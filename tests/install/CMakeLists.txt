# The installed tree and the CMake package: cmake --install into a temporary prefix, a
# find_package(mcsp) project built and run against it, the tree moved and still planning.
add_test(NAME install_package
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install_package PROPERTIES LABELS install TIMEOUT 900)
