# tests/fuzz: libFuzzer harnesses, one per input format (GRASPSCOPE_FUZZ=ON; see scripts/fuzz.sh).
# The whole tree is compiled with coverage hooks and -fsanitize=address,undefined by
# cmake/sanitizers.cmake so coverage reaches into io/ and engine/; only the harnesses link
# libFuzzer's main.
# With GCC (build-fuzz-gcc, scripts/configure_hardening.sh gcc) only the harnesses clang cannot
# build are made: the LibTorch weight files. They link a copy of clang's libFuzzer whose
# __sanitizer_cov_trace_pc is weak, replaced by gcc_coverage_bridge.cpp (its header says why).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  file(GLOB GRASPSCOPE_LIBFUZZER_ARCHIVES
       /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a)
  if(NOT GRASPSCOPE_LIBFUZZER_ARCHIVES)
    message(FATAL_ERROR "GRASPSCOPE_FUZZ with GCC needs clang's libFuzzer (Debian: clang-14)")
  endif()
  list(GET GRASPSCOPE_LIBFUZZER_ARCHIVES 0 GRASPSCOPE_LIBFUZZER_ARCHIVE)
  set(GRASPSCOPE_LIBFUZZER_GCC ${CMAKE_BINARY_DIR}/lib/libfuzzer_for_gcc.a)
  add_custom_command(
    OUTPUT ${GRASPSCOPE_LIBFUZZER_GCC}
    COMMAND ${CMAKE_OBJCOPY} --weaken-symbol=__sanitizer_cov_trace_pc
            ${GRASPSCOPE_LIBFUZZER_ARCHIVE} ${GRASPSCOPE_LIBFUZZER_GCC}
    DEPENDS ${GRASPSCOPE_LIBFUZZER_ARCHIVE}
    COMMENT "libFuzzer with a weak __sanitizer_cov_trace_pc, for the GCC harnesses")
  add_custom_target(graspscope_libfuzzer_for_gcc DEPENDS ${GRASPSCOPE_LIBFUZZER_GCC})
  add_library(graspscope_gcc_coverage_bridge OBJECT gcc_coverage_bridge.cpp)
endif()

# A harness: its source, linked to libFuzzer's main (clang: -fsanitize=fuzzer; GCC: the bridge).
function(graspscope_fuzz_harness name source)
  add_executable(fuzz_${name} ${source})
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_sources(fuzz_${name} PRIVATE $<TARGET_OBJECTS:graspscope_gcc_coverage_bridge>)
    add_dependencies(fuzz_${name} graspscope_libfuzzer_for_gcc)
    target_link_libraries(fuzz_${name} PRIVATE ${GRASPSCOPE_LIBFUZZER_GCC})
  else()
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
  set(GRASPSCOPE_FUZZ_TARGETS ${GRASPSCOPE_FUZZ_TARGETS} fuzz_${name} PARENT_SCOPE)
endfunction()

if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
set(GRASPSCOPE_FUZZ_HARNESSES npy npz grasp_group mat png ply pcd view_json annotation replay
    bundle sdf gripper_spec obj intrinsics)
foreach(name ${GRASPSCOPE_FUZZ_HARNESSES})
  graspscope_fuzz_harness(${name} ${name}_fuzz.cpp graspscope_io graspscope_io_annotation)
endforeach()
# The pickle of torch.save checkpoints: torch-free (engine/gsnet/python_pickle), so it builds
# with clang although the LibTorch plugin does not.
if(TARGET graspscope_gsnet)
  graspscope_fuzz_harness(pickle pickle_fuzz.cpp graspscope_gsnet)
endif()
endif()
if(TARGET graspscope_gsnet_net)
  graspscope_fuzz_harness(weights weights_fuzz.cpp graspscope_gsnet_net)
  # Not a harness: writes the graspscope-format seed of fuzz_weights (see its header).
  add_executable(make_weights_seed make_weights_seed.cpp)
  target_link_libraries(make_weights_seed PRIVATE graspscope_gsnet_net)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # It links instrumented objects but no libFuzzer: the bridge resolves their hooks.
    target_sources(make_weights_seed PRIVATE $<TARGET_OBJECTS:graspscope_gcc_coverage_bridge>)
    target_link_libraries(make_weights_seed PRIVATE ${GRASPSCOPE_LIBFUZZER_GCC})
    add_dependencies(make_weights_seed graspscope_libfuzzer_for_gcc)
  endif()
else()
  # The clang build has no LibTorch plugin (engine/CMakeLists.txt): fuzz_weights comes from
  # build-fuzz-gcc; the pickle inside the published checkpoints is fuzzed here by fuzz_pickle.
  message(STATUS "graspscope: fuzz_weights not built with clang (see build-fuzz-gcc)")
endif()
add_custom_target(graspscope_fuzzers DEPENDS ${GRASPSCOPE_FUZZ_TARGETS})
