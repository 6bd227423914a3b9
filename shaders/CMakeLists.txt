# shaders: real .glsl files, embedded into a generated header at build time.
file(GLOB GRASPSCOPE_SHADER_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl)
list(SORT GRASPSCOPE_SHADER_FILES)
graspscope_embed_files(TARGET graspscope_shaders NAMESPACE shaders
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/graspscope_shaders.h
  SOURCES ${GRASPSCOPE_SHADER_FILES})
