# Sanitizer and fuzzing builds: flags for every target of the tree, so a report can point into
# engine/ or io/ and not only at the harness or test that called them. Use a build folder of
# their own (build-asan, build-fuzz): the flags change every object file.
if(GRASPSCOPE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GRASPSCOPE_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14 "
                        "-DCMAKE_C_COMPILER=clang-14")
  endif()
  set(GRASPSCOPE_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(GRASPSCOPE_SANITIZE)
  # -fno-sanitize-recover: UBSan reports fail the test instead of scrolling by.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined)
endif()
