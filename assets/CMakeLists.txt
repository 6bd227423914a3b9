# assets: data the binary embeds (gripper dimensions), kept as editable files.
file(GLOB GRASPSCOPE_GRIPPER_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/grippers/*.json)
list(SORT GRASPSCOPE_GRIPPER_FILES)
graspscope_embed_files(TARGET graspscope_assets NAMESPACE assets
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/graspscope_assets.h
  SOURCES ${GRASPSCOPE_GRIPPER_FILES})

# The shipped GSNet model, where the binaries look for it (io/formats/install_layout.h): build/share/
# graspscope/ in the build tree, P/share/graspscope/ once installed.
configure_file(models/gsnet_small.pt ${CMAKE_BINARY_DIR}/share/graspscope/models/gsnet_small.pt
               COPYONLY)
install(FILES models/gsnet_small.pt DESTINATION ${CMAKE_INSTALL_DATADIR}/graspscope/models
        COMPONENT runtime)

# The page of `graspscope serve` (HTML, JavaScript, CSS): embedded, so the server reads nothing
# from disk to serve it and an install needs no web folder.
file(GLOB GRASPSCOPE_WEB_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/*.html
     ${CMAKE_CURRENT_SOURCE_DIR}/web/*.js ${CMAKE_CURRENT_SOURCE_DIR}/web/*.css)
list(SORT GRASPSCOPE_WEB_FILES)
graspscope_embed_files(TARGET graspscope_web NAMESPACE web
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/graspscope_web.h
  SOURCES ${GRASPSCOPE_WEB_FILES})
