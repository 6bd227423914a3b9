# Warnings for our own targets only (third-party headers are included as SYSTEM).
function(graspscope_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-unused-parameter)
  # GCC 12 reports false -Wrestrict/-Wstringop-overflow on std::string concatenation at -O2
  # (GCC bug 105329); they are noise, not findings. clang has neither option.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-restrict -Wno-stringop-overflow)
  endif()
endfunction()
