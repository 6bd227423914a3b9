# tests/fuzz: libFuzzer harnesses, one per input format (GRASPSCOPE_FUZZ=ON, clang only; see
# scripts/fuzz.sh). The whole tree is compiled with -fsanitize=fuzzer-no-link,address,undefined
# by the top-level CMakeLists so coverage reaches into io/ and engine/; only the harnesses
# link libFuzzer's main.
set(GRASPSCOPE_FUZZ_HARNESSES npy npz grasp_group mat png ply pcd view_json annotation replay
    bundle sdf gripper_spec obj)
foreach(name ${GRASPSCOPE_FUZZ_HARNESSES})
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(fuzz_${name} PRIVATE graspscope_io graspscope_io_annotation)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  list(APPEND GRASPSCOPE_FUZZ_TARGETS fuzz_${name})
endforeach()
# The pickle of torch.save checkpoints: torch-free (engine/gsnet/python_pickle), so it builds
# with clang although the LibTorch plugin does not.
if(TARGET graspscope_gsnet)
  add_executable(fuzz_pickle pickle_fuzz.cpp)
  target_link_libraries(fuzz_pickle PRIVATE graspscope_gsnet)
  target_link_options(fuzz_pickle PRIVATE -fsanitize=fuzzer)
  list(APPEND GRASPSCOPE_FUZZ_TARGETS fuzz_pickle)
endif()
if(TARGET graspscope_gsnet_net)
  add_executable(fuzz_weights weights_fuzz.cpp)
  target_link_libraries(fuzz_weights PRIVATE graspscope_gsnet_net)
  target_link_options(fuzz_weights PRIVATE -fsanitize=fuzzer)
  list(APPEND GRASPSCOPE_FUZZ_TARGETS fuzz_weights)
  # Not a harness: writes the graspscope-format seed of fuzz_weights (see its header).
  add_executable(make_weights_seed make_weights_seed.cpp)
  target_link_libraries(make_weights_seed PRIVATE graspscope_gsnet_net)
else()
  # The clang build has no LibTorch plugin (engine/CMakeLists.txt): no weights harness; the
  # pickle inside the published checkpoints is fuzzed by fuzz_pickle.
  message(STATUS "graspscope: fuzz_weights not built (no graspscope_gsnet_net with this compiler)")
endif()
add_custom_target(graspscope_fuzzers DEPENDS ${GRASPSCOPE_FUZZ_TARGETS})
