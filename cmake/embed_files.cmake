# Embeds text files (the .glsl shaders of shaders/, the gripper specs of assets/) into a
# generated header at build time, so they stay editable files while the binary needs no file
# at run time.
#
# graspscope_embed_files(TARGET name OUTPUT header.h NAMESPACE ns SOURCES a.glsl b.glsl ...)
function(graspscope_embed_files)
  cmake_parse_arguments(ARG "" "TARGET;OUTPUT;NAMESPACE" "SOURCES" ${ARGN})
  add_custom_command(
    OUTPUT ${ARG_OUTPUT}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${ARG_OUTPUT} -DNAMESPACE=${ARG_NAMESPACE} "-DSOURCES=${ARG_SOURCES}"
            -P ${CMAKE_SOURCE_DIR}/cmake/embed_files_run.cmake
    DEPENDS ${ARG_SOURCES} ${CMAKE_SOURCE_DIR}/cmake/embed_files_run.cmake
    COMMENT "Embedding ${ARG_TARGET} files"
    VERBATIM)
  add_custom_target(${ARG_TARGET}_gen DEPENDS ${ARG_OUTPUT})
  add_library(${ARG_TARGET} INTERFACE)
  add_dependencies(${ARG_TARGET} ${ARG_TARGET}_gen)
  get_filename_component(dir ${ARG_OUTPUT} DIRECTORY)
  target_include_directories(${ARG_TARGET} INTERFACE ${dir})
endfunction()
