# engine: algorithms and state on Eigen and std containers. No GL, ImGui, PCL or file formats.
add_library(graspscope_engine STATIC
  core/log.cpp
  cloud/point_cloud.cpp
  geometry/plane_fit.cpp
  camera/view_spec.cpp
  frame/back_projection.cpp
  color/colormap.cpp
  scene/point_style.cpp
  scene/procedural_scene.cpp
)
target_include_directories(graspscope_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(graspscope_engine PUBLIC Eigen3::Eigen)
graspscope_warnings(graspscope_engine)
