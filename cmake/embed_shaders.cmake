# Embeds the real .glsl files of shaders/ into a generated header at build time, so the
# shaders stay editable files while the binary needs no file at run time.
#
# graspscope_embed_shaders(TARGET name OUTPUT header.h SOURCES a.glsl b.glsl ...)
function(graspscope_embed_shaders)
  cmake_parse_arguments(ARG "" "TARGET;OUTPUT" "SOURCES" ${ARGN})
  add_custom_command(
    OUTPUT ${ARG_OUTPUT}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${ARG_OUTPUT} "-DSOURCES=${ARG_SOURCES}"
            -P ${CMAKE_SOURCE_DIR}/cmake/embed_shaders_run.cmake
    DEPENDS ${ARG_SOURCES} ${CMAKE_SOURCE_DIR}/cmake/embed_shaders_run.cmake
    COMMENT "Embedding ${CMAKE_CURRENT_LIST_DIR} shaders"
    VERBATIM)
  add_custom_target(${ARG_TARGET}_gen DEPENDS ${ARG_OUTPUT})
  add_library(${ARG_TARGET} INTERFACE)
  add_dependencies(${ARG_TARGET} ${ARG_TARGET}_gen)
  get_filename_component(dir ${ARG_OUTPUT} DIRECTORY)
  target_include_directories(${ARG_TARGET} INTERFACE ${dir})
endfunction()
