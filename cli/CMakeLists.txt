# mcsp::cli — what every program's command line does alike, on CLI11 (cli/command.h): --help,
# --version, one line and exit 2 for a bad argument, checked numbers; and the --domain/--tag
# options of the fleet's programs (cli/dds_options.h, with transport's tag check). Programs link
# it; the libraries below them (core, io, solver, transport) never do.
add_library(mcsp_cli STATIC command.cc dds_options.cc)
add_library(mcsp::cli ALIAS mcsp_cli)
mcsp_layer(mcsp_cli cli)
target_link_libraries(mcsp_cli PUBLIC CLI11::CLI11 mcsp::transport)
target_compile_options(mcsp_cli PRIVATE ${MCSP_WARNINGS})
target_compile_definitions(mcsp_cli PRIVATE MCSP_VERSION="${PROJECT_VERSION}")
