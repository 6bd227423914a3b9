# bench: timing programs (not tests). Figures go to docs/benchmarks.md.
add_executable(bench_render_stages render_stages.cpp)
target_link_libraries(bench_render_stages PRIVATE graspscope_cli)
target_include_directories(bench_render_stages PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_render_stages PRIVATE
  GRASPSCOPE_SHARED_DIR="${GRASPSCOPE_SHARED_DIR}"
  GRASPSCOPE_BINARY="$<TARGET_FILE:graspscope>")

add_executable(bench_grasps grasp_bench.cpp)
target_link_libraries(bench_grasps PRIVATE graspscope_cli)
target_include_directories(bench_grasps PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_grasps PRIVATE GRASPSCOPE_SHARED_DIR="${GRASPSCOPE_SHARED_DIR}")

add_executable(bench_synth synth_bench.cpp)
target_link_libraries(bench_synth PRIVATE graspscope_cli)
target_include_directories(bench_synth PRIVATE ${PROJECT_SOURCE_DIR})

add_executable(bench_graspness graspness_bench.cpp)
target_link_libraries(bench_graspness PRIVATE graspscope_cli)
target_include_directories(bench_graspness PRIVATE ${PROJECT_SOURCE_DIR})

# Benchmarks added as single files bench/*_bench_standalone.cpp get one executable each.
file(GLOB GRASPSCOPE_STANDALONE_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench_standalone.cpp)
foreach(source ${GRASPSCOPE_STANDALONE_BENCHES})
  get_filename_component(name ${source} NAME_WE)
  string(REPLACE "_bench_standalone" "" name ${name})
  add_executable(bench_${name} ${source})
  target_link_libraries(bench_${name} PRIVATE graspscope_cli graspscope_interaction graspscope_io_annotation)
  target_include_directories(bench_${name} PRIVATE ${PROJECT_SOURCE_DIR})
endforeach()

add_executable(bench_viewer_frames viewer_frames.cpp)
target_link_libraries(bench_viewer_frames PRIVATE graspscope_cli)
target_include_directories(bench_viewer_frames PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_viewer_frames PRIVATE GRASPSCOPE_SHARED_DIR="${GRASPSCOPE_SHARED_DIR}")

# GSNet inference per stage (links the LibTorch plugin library directly).
if(TARGET graspscope_gsnet_net)
  add_executable(bench_gsnet gsnet_bench.cpp)
  target_link_libraries(bench_gsnet PRIVATE graspscope_gsnet_net graspscope_io)
  target_include_directories(bench_gsnet PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(bench_gsnet PRIVATE GRASPSCOPE_SHARED_DIR="${GRASPSCOPE_SHARED_DIR}"
                             GRASPSCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# annotate-scene's snap against Open3D's RegistrationICP (Open3D is linked here only).
if(TARGET Open3D::Open3D)
  add_executable(bench_icp_open3d icp_open3d_bench.cpp)
  target_link_libraries(bench_icp_open3d PRIVATE graspscope_synth graspscope_engine Open3D::Open3D)
  target_include_directories(bench_icp_open3d PRIVATE ${PROJECT_SOURCE_DIR})
endif()
