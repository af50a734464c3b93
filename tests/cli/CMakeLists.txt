# The command-line helper on its own: numbers, messages, exit statuses.
mcsp_add_test(cli_test SOURCES command_test.cc DEPS mcsp::cli)
target_compile_definitions(cli_test PRIVATE MCSP_VERSION="${PROJECT_VERSION}")
