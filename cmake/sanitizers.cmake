# Sanitizer and fuzzing builds: flags for every target of the tree, so a report can point into
# engine/ or io/ and not only at the harness or test that called them. Use a build folder of
# their own (build-asan, build-fuzz): the flags change every object file.
if(GRASPSCOPE_FUZZ)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    add_compile_options(-fsanitize=fuzzer-no-link)
  elseif(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC (build-fuzz-gcc, the harnesses clang cannot compile): basic-block and comparison hooks,
    # turned into libFuzzer's coverage by tests/fuzz/gcc_coverage_bridge.cpp.
    add_compile_options(-fsanitize-coverage=trace-pc,trace-cmp)
  else()
    message(FATAL_ERROR "GRASPSCOPE_FUZZ needs clang (libFuzzer) or GCC (with the coverage "
                        "bridge): -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14")
  endif()
  set(GRASPSCOPE_SANITIZE ON)
endif()
if(GRASPSCOPE_SANITIZE)
  # -fno-sanitize-recover: UBSan reports fail the test instead of scrolling by.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined)
endif()
