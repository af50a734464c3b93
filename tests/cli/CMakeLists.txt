# The command-line helper on its own: numbers, messages, exit statuses.
mcsp_add_test(cli_test SOURCES command_test.cc DEPS mcsp::cli)
target_compile_definitions(cli_test PRIVATE MCSP_VERSION="${PROJECT_VERSION}")

# Every program in build/bin keeps the conventions: --help, -h, --version, exit 2 on a bogus flag.
add_test(NAME cli_conventions
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_conventions_test.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_VERSION})
set_tests_properties(cli_conventions PROPERTIES TIMEOUT 120)
