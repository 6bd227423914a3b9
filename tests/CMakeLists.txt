# tests: GoogleTest via CTest in three tiers (labels engine, render, app).
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(graspscope_test_support STATIC
  support/test_paths.cpp
  support/image_compare.cpp
  support/cli_runner.cpp
  support/frame_fixtures.cpp
  support/scene_grasps.cpp
  support/shared_dataset.cpp

)
target_include_directories(graspscope_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(graspscope_test_support PUBLIC graspscope_io GTest::gtest)
target_compile_definitions(graspscope_test_support PUBLIC
  GRASPSCOPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GRASPSCOPE_SHARED_DIR="${GRASPSCOPE_SHARED_DIR}"
  GRASPSCOPE_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output"
  GRASPSCOPE_CLI_BINARY="$<TARGET_FILE:graspscope>")

# engine tier: algorithms, io and renderer logic on the mock backend; no GL context at all.
add_executable(graspscope_engine_tests
  engine/color/colormap_test.cpp
  engine/camera/view_spec_test.cpp
  engine/camera/picture_framing_test.cpp
  engine/scene/level_of_detail_test.cpp
  engine/frame/back_projection_test.cpp
  engine/cloud/point_cloud_test.cpp
  viewer/render/renderer_mock_test.cpp
  io/formats/npy_test.cpp
  io/formats/frame_io_test.cpp
  io/formats/cloud_files_test.cpp
  io/formats/view_spec_json_test.cpp
  engine/grasp/grasp_grid_test.cpp
  engine/core/reference_sort_test.cpp
  engine/grasp/grasp_nms_test.cpp
  engine/grasp/collision_test.cpp
  io/formats/grasp_io_test.cpp
  io/formats/prediction_bundle_test.cpp
  engine/core/progress_test.cpp
  engine/core/shard_test.cpp
  io/dataset/shard_manifest_test.cpp
  fuzz/fuzz_regressions_test.cpp
  engine/geometry/cloud_distance_test.cpp
  engine/core/parallel_test.cpp
  io/formats/atomic_commit_test.cpp
)

target_link_libraries(graspscope_engine_tests PRIVATE graspscope_test_support graspscope_render
                      graspscope_gsnet GTest::gtest_main)
gtest_discover_tests(graspscope_engine_tests PROPERTIES LABELS engine DISCOVERY_TIMEOUT 60)

# render tier: EGL (Mesa llvmpipe in CI), golden PNGs through the one tolerance helper. Not in
# the sanitizer build (build-fuzz, GRASPSCOPE_SANITIZE): Mesa's llvmpipe JIT is not instrumented,
# and the tier's logic is already covered by the mock renderer of the engine tier.
if(NOT GRASPSCOPE_SANITIZE)
add_executable(graspscope_render_tests
  viewer/render/shader_compile_test.cpp
  viewer/render/golden_render_test.cpp
  viewer/render/sensor_parity_test.cpp
  viewer/render/viewer_upload_test.cpp
  viewer/render/figure_legends_test.cpp
  app/controller/viewer_fixture.cpp
)
target_link_libraries(graspscope_render_tests PRIVATE graspscope_test_support graspscope_cli GTest::gtest_main)
gtest_discover_tests(graspscope_render_tests PROPERTIES LABELS render DISCOVERY_TIMEOUT 60)
endif()

# app tier: build/bin/graspscope end to end on real files.
add_executable(graspscope_app_tests app/cli/cli_test.cpp app/cli/grasp_cli_test.cpp viewer/window/view_window_test.cpp
               viewer/window/view_window_input_test.cpp viewer/window/window_layout_test.cpp
               viewer/window/annotate_scene_window_test.cpp
               app/cli/cli_strictness_test.cpp app/session/bundle_frame_test.cpp
               app/cli/graspness_parameters_test.cpp app/session/annotated_frame_test.cpp
               app/session/output_checks_test.cpp app/cli/trust_test.cpp)

target_link_libraries(graspscope_app_tests PRIVATE graspscope_test_support graspscope_io_annotation nlohmann_json::nlohmann_json
                      GTest::gtest_main)
add_dependencies(graspscope_app_tests graspscope)
gtest_discover_tests(graspscope_app_tests PROPERTIES LABELS app DISCOVERY_TIMEOUT 60)

# app tier, graspscope serve: the HTTP server on loopback and what it serves.
add_executable(graspscope_server_tests app/server/served_files_test.cpp app/server/viewer_server_test.cpp)
target_link_libraries(graspscope_server_tests PRIVATE graspscope_test_support graspscope_server
                      PkgConfig::HTTPLIB nlohmann_json::nlohmann_json GTest::gtest_main)
add_dependencies(graspscope_server_tests graspscope)
gtest_discover_tests(graspscope_server_tests PROPERTIES LABELS app DISCOVERY_TIMEOUT 60)

# app tier, graspscope serve in a real browser: Debian's headless Chromium with SwiftShader's
# WebGL2, driven by chromium-driver through python3-selenium (tests/web/).
add_test(NAME ServeInABrowser
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/web/test_serve_browser.py
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/web)
set_tests_properties(ServeInABrowser PROPERTIES LABELS app TIMEOUT 900 ENVIRONMENT
  "PYTHONDONTWRITEBYTECODE=1;GRASPSCOPE_CLI=$<TARGET_FILE:graspscope>;GRASPSCOPE_SHARED_DIR=${GRASPSCOPE_SHARED_DIR};GRASPSCOPE_TEST_OUTPUT_DIR=${CMAKE_BINARY_DIR}/test-output")

add_test(NAME ServeMovingInABrowser
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/web/test_serve_moving.py
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/web)
set_tests_properties(ServeMovingInABrowser PROPERTIES LABELS app TIMEOUT 600 ENVIRONMENT
  "PYTHONDONTWRITEBYTECODE=1;GRASPSCOPE_CLI=$<TARGET_FILE:graspscope>;GRASPSCOPE_SHARED_DIR=${GRASPSCOPE_SHARED_DIR};GRASPSCOPE_TEST_OUTPUT_DIR=${CMAKE_BINARY_DIR}/test-output")

# ... and under load: 20 browser-like clients on loopback for 8 s each (bench/serve_load.py,
# the benchmark's own checks: no failed request, no lost annotation, the server stops cleanly).
add_test(NAME ServeUnderLoad COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/bench/serve_load.py 20 8)
set_tests_properties(ServeUnderLoad PROPERTIES LABELS app TIMEOUT 600 ENVIRONMENT
  "PYTHONDONTWRITEBYTECODE=1;GRASPSCOPE_CLI=$<TARGET_FILE:graspscope>;GRASPSCOPE_SHARED_DIR=${GRASPSCOPE_SHARED_DIR};GRASPSCOPE_TEST_OUTPUT_DIR=${CMAKE_BINARY_DIR}/test-output")

# engine tier, synthetic scenes: object library, sampling, layout, labels.
set(GRASPSCOPE_SYNTH_TEST_SOURCES
    engine/geometry/mesh_sampling_test.cpp
    engine/synth/grasp_labeler_test.cpp
    engine/synth/object_library_test.cpp
    engine/synth/shapes_test.cpp
    io/dataset/rs_wrt_kn_test.cpp
    io/dataset/object_labels_test.cpp
    io/formats/mesh_readers_test.cpp
    engine/geometry/mesh_repair_test.cpp
    io/dataset/synthetic_dataset_test.cpp
    engine/frame/capture_workspace_test.cpp
    engine/geometry/icp_registration_test.cpp)
add_executable(graspscope_synth_tests ${GRASPSCOPE_SYNTH_TEST_SOURCES})
target_link_libraries(graspscope_synth_tests PRIVATE graspscope_test_support graspscope_synth GTest::gtest_main)
gtest_discover_tests(graspscope_synth_tests PROPERTIES LABELS engine DISCOVERY_TIMEOUT 60)

# engine tier, signed distance grids: buildSdf, textured.sdf files, dex-net's contacts on them,
# label/evaluation agreement, and the `sdf` verb (so it needs the CLI binary).
set(GRASPSCOPE_SDF_TEST_SOURCES
    app/cli/sdf_cli_test.cpp
    engine/eval/label_agreement_test.cpp
    engine/eval/sdf_contacts_test.cpp
    engine/geometry/sdf_builder_test.cpp
    io/formats/sdf_file_test.cpp)
add_executable(graspscope_sdf_tests ${GRASPSCOPE_SDF_TEST_SOURCES})
target_link_libraries(graspscope_sdf_tests PRIVATE graspscope_test_support graspscope_synth graspscope_eval
                      GTest::gtest_main)
add_dependencies(graspscope_sdf_tests graspscope)
gtest_discover_tests(graspscope_sdf_tests PROPERTIES LABELS engine DISCOVERY_TIMEOUT 60)

# engine tier, ground-truth graspness.
add_executable(graspscope_graspness_tests engine/graspness/graspness_test.cpp io/dataset/graspness_dataset_test.cpp)
target_link_libraries(graspscope_graspness_tests PRIVATE graspscope_test_support graspscope_synth graspscope_graspness
                      GTest::gtest_main)
gtest_discover_tests(graspscope_graspness_tests PROPERTIES LABELS engine DISCOVERY_TIMEOUT 60)

# The suites below are named by what they cover; their files sit beside the code they test
# (tests/ mirrors the source folders), so each suite lists them.
set(GRASPSCOPE_interaction_TEST_SOURCES
    engine/interaction/camera_controller_test.cpp
    engine/interaction/picking_test.cpp)
set(GRASPSCOPE_annotation_TEST_SOURCES
    engine/annotation/annotation_session_test.cpp
    engine/annotation/scene_poses_test.cpp
    io/annotation/annotation_durability_test.cpp
    io/annotation/annotation_json_test.cpp
    io/annotation/annotation_sidecar_test.cpp)
set(GRASPSCOPE_eval_TEST_SOURCES
    engine/eval/paired_statistics_test.cpp
    io/dataset/run_comparison_test.cpp
    engine/eval/ap_decomposition_test.cpp
    engine/eval/grasp_explanation_test.cpp
    engine/eval/grasp_matching_test.cpp
    app/cli/eval_cli_test.cpp
    app/cli/explain_cli_test.cpp
    app/cli/label_object_cli_test.cpp
    app/cli/import_capture_cli_test.cpp
    app/cli/annotate_scene_cli_test.cpp
    app/cli/report_cli_test.cpp
    engine/eval/eval_outcomes_test.cpp
    engine/eval/eval_stages_test.cpp
    engine/eval/force_closure_test.cpp
    io/dataset/eval_parity_test.cpp
    io/dataset/eval_synthetic_test.cpp)
set(GRASPSCOPE_gsnet_TEST_SOURCES
    app/cli/gsnet_cli_test.cpp
    app/cli/gsnet_overfit_test.cpp
    app/cli/gsnet_reference_cli_test.cpp
    engine/gsnet/cylinder_query_test.cpp
    engine/gsnet/grasp_decode_test.cpp
    engine/gsnet/gsnet_full_size_test.cpp
    engine/gsnet/input_pipeline_test.cpp
    engine/gsnet/python_pickle_test.cpp
    engine/gsnet/rank_error_test.cpp
    engine/gsnet/seed_selection_test.cpp
    engine/gsnet/torch_zip_test.cpp
    engine/gsnet/training_labels_test.cpp
    io/dataset/gsnet_training_data_test.cpp)
set(GRASPSCOPE_gsnet_net_TEST_SOURCES
    engine/gsnet/net/gsnet_checkpoint_test.cpp
    engine/gsnet/net/gsnet_inference_test.cpp
    engine/gsnet/net/gsnet_loss_test.cpp
    engine/gsnet/net/gsnet_model_test.cpp
    engine/gsnet/net/gsnet_reference_test.cpp
    engine/gsnet/net/gsnet_training_test.cpp
    engine/gsnet/net/sparse_conv_test.cpp
    engine/gsnet/net/torch_threads_env.cpp
    engine/gsnet/net/weight_file_damage_test.cpp)

# engine tier, viewer logic without GL: camera navigation and picking; annotations.
foreach(suite interaction annotation)
  if(GRASPSCOPE_${suite}_TEST_SOURCES)
    add_executable(graspscope_${suite}_tests ${GRASPSCOPE_${suite}_TEST_SOURCES})
    target_link_libraries(graspscope_${suite}_tests PRIVATE graspscope_test_support graspscope_interaction
                          graspscope_io_annotation GTest::gtest_main)
    gtest_discover_tests(graspscope_${suite}_tests PROPERTIES LABELS engine DISCOVERY_TIMEOUT 60)
  endif()
endforeach()

# engine tier, the window's logic without GL: controller, replay files, view states.
add_executable(graspscope_viewer_tests app/controller/viewer_fixture.cpp app/controller/viewer_controller_test.cpp
               io/formats/replay_script_test.cpp app/controller/viewer_navigation_test.cpp
               app/controller/signed_error_test.cpp app/controller/seed_reach_test.cpp
               app/controller/annotation_binding_test.cpp app/session/compared_runs_test.cpp)
target_link_libraries(graspscope_viewer_tests PRIVATE graspscope_test_support graspscope_cli GTest::gtest_main)
gtest_discover_tests(graspscope_viewer_tests PROPERTIES LABELS engine DISCOVERY_TIMEOUT 60)

# engine tier, one target per suite: eval (GraspNet evaluation), gsnet
# (GSNet's torch-free pieces), gsnet_net (the LibTorch network). gsnet_net needs the network
# plugin, which a clang build (build-fuzz) does not have (engine/CMakeLists.txt says why); the
# plain GCC build runs it.
set(GRASPSCOPE_FOLDER_SUITES eval gsnet gsnet_net)
if(NOT TARGET graspscope_gsnet_net)
  list(REMOVE_ITEM GRASPSCOPE_FOLDER_SUITES gsnet_net)
endif()
foreach(suite ${GRASPSCOPE_FOLDER_SUITES})
  if(GRASPSCOPE_${suite}_TEST_SOURCES)
    add_executable(graspscope_${suite}_tests ${GRASPSCOPE_${suite}_TEST_SOURCES})
    target_link_libraries(graspscope_${suite}_tests PRIVATE graspscope_test_support GTest::gtest_main)
    if(suite STREQUAL "eval")
      target_link_libraries(graspscope_${suite}_tests PRIVATE graspscope_synth graspscope_eval)
      add_dependencies(graspscope_${suite}_tests graspscope)
    elseif(suite STREQUAL "gsnet")
      target_link_libraries(graspscope_${suite}_tests PRIVATE graspscope_gsnet graspscope_eval)
      add_dependencies(graspscope_${suite}_tests graspscope)
    else()
      target_link_libraries(graspscope_${suite}_tests PRIVATE graspscope_gsnet_net)
    endif()
    # Torch's OpenMP threads spin-wait against OpenBLAS's threads on two cores (4–6x slower);
    # libgomp reads its wait policy only when it loads.
    gtest_discover_tests(graspscope_${suite}_tests PROPERTIES LABELS engine
                         ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE" DISCOVERY_TIMEOUT 120)
  endif()
endforeach()


# Sharded batch jobs end to end (shell scripts on build/bin/graspscope): N = 3 shards as local
# processes, and (label cluster, root only, else skipped) a real one-node Slurm started by the
# test with a job array and its dependent merge job.
add_test(NAME ShardLocalProcesses
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/shard_local_test.sh
                 $<TARGET_FILE:graspscope> ${CMAKE_BINARY_DIR}/test-output/shard_local)
set_tests_properties(ShardLocalProcesses PROPERTIES LABELS app TIMEOUT 900)
add_test(NAME SlurmLocalCluster
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_local_test.sh
                 $<TARGET_FILE:graspscope> ${CMAKE_BINARY_DIR}/test-output/slurm_local)
# RUN_SERIAL: its daemons and jobs want the machine's cores to themselves.
set_tests_properties(SlurmLocalCluster PROPERTIES LABELS cluster TIMEOUT 1800 SKIP_RETURN_CODE 77
                     RUN_SERIAL TRUE)

# The include rules of docs/ARCHITECTURE.md (scripts/check_includes.py) hold for the source tree,
# and the checker fails on a tree that breaks them.
add_test(NAME IncludeRules COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_includes.py
         ${PROJECT_SOURCE_DIR})
add_test(NAME IncludeRulesCatchAnUpwardInclude
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_includes.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/include_rules/fixture)
set_tests_properties(IncludeRulesCatchAnUpwardInclude PROPERTIES WILL_FAIL TRUE)
set_tests_properties(IncludeRules IncludeRulesCatchAnUpwardInclude PROPERTIES LABELS engine)
# Each target links the libraries whose headers it includes (CMake's file API; top-level
# CMakeLists.txt asks for the codemodel), and the checker catches its own cases.
add_test(NAME LinkRules COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_links.py
         ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
add_test(NAME LinkRulesSelftest
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_links.py --selftest)
set_tests_properties(LinkRules LinkRulesSelftest PROPERTIES LABELS engine)
add_test(NAME FormatCheck COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_format.sh)
set_tests_properties(FormatCheck PROPERTIES LABELS engine SKIP_RETURN_CODE 77)

# An install that needs no build tree: cmake --install into a prefix that is then moved, and
# pip install into a venv (tests/install/install_test.sh).
if(GRASPSCOPE_BUILD_PYTHON)
  add_test(NAME InstallWithoutTheBuildTree
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${CMAKE_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-output/install pip)
  # RUN_SERIAL: pip runs `cmake --build` on this tree (up to date, so it compiles nothing).
  set_tests_properties(InstallWithoutTheBuildTree PROPERTIES LABELS app TIMEOUT 900 RUN_SERIAL TRUE)
endif()

# python tier: the Python module's pytest suites (tests/python/test_*.py), one CTest test per
# file, each comparing the module with build/bin/graspscope on the same inputs.
if(GRASPSCOPE_BUILD_PYTHON)
  file(GLOB GRASPSCOPE_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(file ${GRASPSCOPE_PYTHON_TESTS})
    get_filename_component(name ${file} NAME_WE)
    string(REPLACE "test_" "python_" name ${name})
    add_test(NAME ${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(${name} PROPERTIES LABELS python TIMEOUT 900 ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;GRASPSCOPE_CLI=$<TARGET_FILE:graspscope>;GRASPSCOPE_BUILD_DIR=${CMAKE_BINARY_DIR};GRASPSCOPE_SHARED_DIR=${GRASPSCOPE_SHARED_DIR};GRASPSCOPE_TEST_OUTPUT_DIR=${CMAKE_BINARY_DIR}/test-output;OMP_WAIT_POLICY=PASSIVE")
  endforeach()
endif()
