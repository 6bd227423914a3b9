# io: every file format, converting to engine types.
add_library(graspscope_io STATIC
  atomic_file.cpp
  png_io.cpp
  npy.cpp
  mat_file.cpp
  frame_loader.cpp
  cloud_files.cpp
  cloud_headers.cpp
  npy_cloud.cpp
  input.cpp
  view_spec_json.cpp
  model_names.cpp
  plugin_loader.cpp
  install_layout.cpp
  npz.cpp
  npy_stream.cpp
  grasp_label_files.cpp
  synthetic_dataset.cpp
  dataset_grasps.cpp
  graspness_files.cpp
  view_landscape.cpp
  prediction_bundle.cpp
  replay_script.cpp
  eval_dataset.cpp
  eval_results.cpp
  eval_run.cpp
  shard_manifest.cpp
  grasp_files.cpp
  graspnet_layout.cpp
  annotation_xml.cpp
  mesh_files.cpp
  sdf_file.cpp
  dataset_frames.cpp
  gsnet_training_data.cpp
)

target_link_libraries(graspscope_io
  PUBLIC graspscope_engine graspscope_synth graspscope_graspness graspscope_annotation graspscope_interaction graspscope_eval
         graspscope_gsnet
  PRIVATE PNG::PNG PkgConfig::MATIO PkgConfig::LIBZIP nlohmann_json::nlohmann_json graspscope_assets ${CMAKE_DL_LIBS})
graspscope_warnings(graspscope_io)

# Reader plugins: Open3D (PLY) and PCL (PCD) types stay inside these modules, which load only
# when such a file is read (linking both into the CLI cost ~140 ms per process start).
function(graspscope_reader_plugin name source)
  add_library(${name} MODULE ${source} atomic_file.cpp)
  set_target_properties(${name} PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_link_libraries(${name} PRIVATE graspscope_engine ${ARGN})
  graspscope_warnings(${name})
endfunction()
graspscope_reader_plugin(graspscope_ply plugins/ply_plugin.cpp Open3D::Open3D)
graspscope_reader_plugin(graspscope_pcd plugins/pcd_plugin.cpp ${PCL_LIBRARIES})
target_include_directories(graspscope_pcd SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(graspscope_pcd PRIVATE ${PCL_DEFINITIONS})
add_dependencies(graspscope_io graspscope_ply graspscope_pcd)

# io/annotation: the annotation sidecar (JSON, atomic saves) and its exports.
file(GLOB GRASPSCOPE_IO_ANNOTATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/annotation/*.cpp)
if(GRASPSCOPE_IO_ANNOTATION_SOURCES)
  add_library(graspscope_io_annotation STATIC ${GRASPSCOPE_IO_ANNOTATION_SOURCES})
  target_link_libraries(graspscope_io_annotation PUBLIC graspscope_io graspscope_annotation
                        PRIVATE nlohmann_json::nlohmann_json)
  graspscope_warnings(graspscope_io_annotation)
else()
  add_library(graspscope_io_annotation INTERFACE)
  target_link_libraries(graspscope_io_annotation INTERFACE graspscope_io graspscope_annotation)
endif()
