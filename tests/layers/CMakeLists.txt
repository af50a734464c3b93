# The layer table of docs/architecture.md, checked over every #include of the tree.
add_test(NAME layer_includes
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layer_check_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(layer_includes PROPERTIES TIMEOUT 60)
