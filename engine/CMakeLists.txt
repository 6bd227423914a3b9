# engine: algorithms and state on Eigen and std containers. No GL, ImGui, PCL or file formats.
add_library(graspscope_engine STATIC
  core/log.cpp
  core/parallel.cpp
  core/progress.cpp
  core/reference_sort.cpp
  core/shard.cpp

  cloud/point_cloud.cpp
  geometry/plane_fit.cpp
  camera/view_spec.cpp
  camera/view_fit.cpp
  frame/back_projection.cpp
  frame/capture_workspace.cpp
  frame/depth_normals.cpp
  color/colormap.cpp
  image/line_plot.cpp
  scene/point_style.cpp
  scene/grasp_style.cpp
  scene/overlay_style.cpp
  scene/picture_settings.cpp
  scene/histogram.cpp
  scene/level_of_detail.cpp


  scene/procedural_scene.cpp
  geometry/voxel_grid.cpp
  geometry/mesh.cpp
  geometry/mesh_repair.cpp
  geometry/ray_caster.cpp
  geometry/sdf_builder.cpp
  geometry/mesh_sampling.cpp
  geometry/kd_tree.cpp
  geometry/icp_registration.cpp
  geometry/cloud_distance.cpp




  grasp/grasp.cpp
  grasp/grasp_grid.cpp
  grasp/gripper.cpp
  grasp/grasp_nms.cpp
  grasp/model_free_collision.cpp
  grasp/grasp_selection.cpp
  grasp/grasp_inspection.cpp

  grasp/label_grasps.cpp

)
target_include_directories(graspscope_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(graspscope_engine PUBLIC Eigen3::Eigen Threads::Threads PRIVATE embree nanoflann::nanoflann)


# Grasp NMS and collision tests must reproduce the reference's float64 results bit for bit:
# never contract a*b+c into an FMA.
target_compile_options(graspscope_engine PRIVATE -ffp-contract=off)
graspscope_warnings(graspscope_engine)

# engine/synth: synthetic GraspNet-style scenes (object library, scene layout, labels).
file(GLOB GRASPSCOPE_SYNTH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/synth/*.cpp)
add_library(graspscope_synth STATIC ${GRASPSCOPE_SYNTH_SOURCES})
target_link_libraries(graspscope_synth PUBLIC graspscope_engine graspscope_eval)
target_compile_options(graspscope_synth PRIVATE -ffp-contract=off)
graspscope_warnings(graspscope_synth)

# engine/graspness: ground-truth graspness from labels (point-wise and view-wise).
add_library(graspscope_graspness STATIC graspness/workspace_mask.cpp graspness/graspness.cpp)
target_link_libraries(graspscope_graspness PUBLIC graspscope_engine)
graspscope_warnings(graspscope_graspness)

# engine/interaction: camera navigation maths and CPU picking for the viewer (no GL).
file(GLOB GRASPSCOPE_INTERACTION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/interaction/*.cpp)
if(GRASPSCOPE_INTERACTION_SOURCES)
  add_library(graspscope_interaction STATIC ${GRASPSCOPE_INTERACTION_SOURCES})
else()
  add_library(graspscope_interaction INTERFACE)
endif()
if(GRASPSCOPE_INTERACTION_SOURCES)
  target_link_libraries(graspscope_interaction PUBLIC graspscope_engine)
  graspscope_warnings(graspscope_interaction)
else()
  target_link_libraries(graspscope_interaction INTERFACE graspscope_engine)
endif()

# engine/annotation: grasp verdicts and point labels with undo/redo (no files).
file(GLOB GRASPSCOPE_ANNOTATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/annotation/*.cpp)
if(GRASPSCOPE_ANNOTATION_SOURCES)
  add_library(graspscope_annotation STATIC ${GRASPSCOPE_ANNOTATION_SOURCES})
else()
  add_library(graspscope_annotation INTERFACE)
endif()
if(GRASPSCOPE_ANNOTATION_SOURCES)
  target_link_libraries(graspscope_annotation PUBLIC graspscope_engine)
  graspscope_warnings(graspscope_annotation)
else()
  target_link_libraries(graspscope_annotation INTERFACE graspscope_engine)
endif()

# engine/eval: GraspNet-1Billion's evaluation with a verdict per grasp (contacts on meshes).
add_library(graspscope_eval STATIC eval/grasp_evaluation.cpp eval/eval_collision.cpp eval/grasp_explanation.cpp eval/grasp_matching.cpp eval/ap_decomposition.cpp eval/paired_statistics.cpp eval/force_closure.cpp eval/dexnet_contacts.cpp
            eval/verdict_category.cpp)
target_link_libraries(graspscope_eval PUBLIC graspscope_engine)
target_compile_options(graspscope_eval PRIVATE -ffp-contract=off)
graspscope_warnings(graspscope_eval)

# engine/gsnet: GSNet's torch-free pieces (graspable FPS, cylinder grouping, decoding, training
# labels) on Eigen and std containers.
file(GLOB GRASPSCOPE_GSNET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gsnet/*.cpp)
if(GRASPSCOPE_GSNET_SOURCES)
  add_library(graspscope_gsnet STATIC ${GRASPSCOPE_GSNET_SOURCES})
  target_link_libraries(graspscope_gsnet PUBLIC graspscope_engine graspscope_graspness PRIVATE nanoflann::nanoflann)
  graspscope_warnings(graspscope_gsnet)
endif()

# engine/gsnet/net: the network on LibTorch (sparse convolution, backbone, heads, losses). Torch
# stays inside these sources; compiling one TU that includes torch costs ~25 s, so keep them few.
file(GLOB GRASPSCOPE_GSNET_NET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gsnet/net/*.cpp)
# Debian 12's LibTorch 1.13 headers do not compile with clang 14 in C++20: ATen/core/List.h moves
# a std::vector<c10::IValue> while IValue is still incomplete, and libstdc++ 12's constexpr vector
# makes clang instantiate that move on the spot (GCC defers it). Our sources need C++20 (std::span,
# std::erase_if), so a clang build (build-fuzz) has no network plugin: no `detect`, no fuzz_weights.
if(GRASPSCOPE_GSNET_NET_SOURCES AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(STATUS "graspscope: the GSNet network (LibTorch) is not built with clang; see engine/CMakeLists.txt")
  set(GRASPSCOPE_GSNET_NET_SOURCES "")
endif()
if(GRASPSCOPE_GSNET_NET_SOURCES)
  find_package(Torch REQUIRED GLOBAL)
  add_library(graspscope_gsnet_net SHARED ${GRASPSCOPE_GSNET_NET_SOURCES})
  target_link_libraries(graspscope_gsnet_net PUBLIC graspscope_engine ${TORCH_LIBRARIES})
  if(TARGET graspscope_gsnet)
    target_link_libraries(graspscope_gsnet_net PUBLIC graspscope_gsnet)
  endif()
  # at::parallel_for is a header template: without -fopenmp in *our* translation units it runs
  # every range inline on the calling thread (Debian's LibTorch uses the OpenMP backend), and the
  # sparse convolution's row split used one core of two. libgomp is what LibTorch links already.
  find_package(OpenMP COMPONENTS CXX)
  if(OpenMP_CXX_FOUND)
    target_link_libraries(graspscope_gsnet_net PRIVATE OpenMP::OpenMP_CXX)
  else()
    message(WARNING "graspscope: no OpenMP for ${CMAKE_CXX_COMPILER_ID}: GSNet's sparse "
                    "convolution will run on one thread")
  endif()
  set_target_properties(graspscope_gsnet_net PROPERTIES POSITION_INDEPENDENT_CODE ON
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
endif()
