# mcsp_layer(TARGET FOLDER): the target's public include path is a folder of the build tree that
# holds only FOLDER of the source tree (as a symbolic link), so a library sees the headers of
# its own folder and of the libraries it links, and nothing else: an include the layer table of
# docs/architecture.md does not allow fails to compile (and scripts/check_layers.py names it).
function(mcsp_layer target folder)
  set(root ${CMAKE_BINARY_DIR}/layers/${target})
  get_filename_component(parent ${root}/${folder} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  if(NOT IS_SYMLINK ${root}/${folder})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${root}/${folder} SYMBOLIC)
  endif()
  # Installed, the headers of every layer sit side by side under include/mcsp (cmake/mcsp_install.cmake).
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${root}>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/mcsp>)
endfunction()
