# assets: data the binary embeds (gripper dimensions), kept as editable files.
file(GLOB GRASPSCOPE_GRIPPER_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/grippers/*.json)
list(SORT GRASPSCOPE_GRIPPER_FILES)
graspscope_embed_files(TARGET graspscope_assets NAMESPACE assets
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/graspscope_assets.h
  SOURCES ${GRASPSCOPE_GRIPPER_FILES})
