# io: file formats (formats/) and dataset pipelines (dataset/), converting to engine types.
# formats/: each file format, converting to engine types (nothing of synth, eval or gsnet);
# dataset/: the GraspNet layout and the batch pipelines built on the formats.
# scripts/check_includes.py keeps formats/ from including dataset/.
add_library(graspscope_io STATIC
  formats/annotation_xml.cpp
  formats/atomic_file.cpp
  formats/folder_lock.cpp
  formats/intrinsics_file.cpp
  formats/cloud_files.cpp
  formats/cloud_headers.cpp
  formats/frame_loader.cpp
  formats/grasp_files.cpp
  formats/grasp_label_files.cpp
  formats/install_layout.cpp
  formats/mat_file.cpp
  formats/mesh_files.cpp
  formats/mesh_readers.cpp
  formats/npy.cpp
  formats/npy_cloud.cpp
  formats/npy_stream.cpp
  formats/npz.cpp
  formats/plugin_loader.cpp
  formats/png_io.cpp
  formats/prediction_bundle.cpp
  formats/replay_script.cpp
  formats/sdf_file.cpp
  formats/train_curves.cpp
  formats/view_spec_json.cpp
  formats/json_text.cpp
  dataset/dataset_frames.cpp
  dataset/capture_import.cpp
  dataset/dataset_grasps.cpp
  dataset/eval_dataset.cpp
  dataset/eval_results.cpp
  dataset/eval_json.cpp
  dataset/report_decomposition.cpp
  dataset/run_comparison.cpp
  dataset/grasp_transitions.cpp
  dataset/compare_report.cpp
  dataset/object_labels.cpp
  dataset/eval_run.cpp
  dataset/graspness_files.cpp
  dataset/graspnet_layout.cpp
  dataset/report_page.cpp
  dataset/gsnet_training_data.cpp
  dataset/input.cpp
  dataset/model_names.cpp
  dataset/shard_manifest.cpp
  dataset/synthetic_dataset.cpp
  dataset/scene_collision_labels.cpp
  dataset/scene_pose_file.cpp
  dataset/annotated_scene.cpp
  dataset/view_landscape.cpp
)

target_link_libraries(graspscope_io
  PUBLIC graspscope_engine graspscope_synth graspscope_graspness graspscope_annotation graspscope_interaction graspscope_eval
         graspscope_gsnet
  PRIVATE PNG::PNG PkgConfig::MATIO PkgConfig::LIBZIP nlohmann_json::nlohmann_json graspscope_assets ${CMAKE_DL_LIBS})
graspscope_warnings(graspscope_io)

# Reader plugins: Open3D (PLY) and PCL (PCD) types stay inside these modules, which load only
# when such a file is read (linking both into the CLI cost ~140 ms per process start).
function(graspscope_reader_plugin name source)
  add_library(${name} MODULE ${source} formats/atomic_file.cpp)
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
