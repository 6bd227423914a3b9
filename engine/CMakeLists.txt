# engine: algorithms and state on Eigen and std containers. No GL, ImGui, PCL or file formats.
add_library(graspscope_engine STATIC
  core/log.cpp
  cloud/point_cloud.cpp
  geometry/plane_fit.cpp
  camera/view_spec.cpp
  frame/back_projection.cpp
  color/colormap.cpp
  scene/point_style.cpp
  scene/grasp_style.cpp
  scene/procedural_scene.cpp
  geometry/voxel_grid.cpp
  grasp/grasp.cpp
  grasp/grasp_grid.cpp
  grasp/gripper.cpp
  grasp/grasp_nms.cpp
  grasp/model_free_collision.cpp
  grasp/grasp_selection.cpp
)
target_include_directories(graspscope_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(graspscope_engine PUBLIC Eigen3::Eigen Threads::Threads)
# Grasp NMS and collision tests must reproduce the reference's float64 results bit for bit:
# never contract a*b+c into an FMA.
target_compile_options(graspscope_engine PRIVATE -ffp-contract=off)
graspscope_warnings(graspscope_engine)
