cmake_minimum_required(VERSION 3.22)
# C must be enabled: Debian's VTK 9.1 (pulled in by PCL) calls find_package(MPI COMPONENTS C).
project(graspscope VERSION 0.1.0 LANGUAGES C CXX)

# The targets, their sources and links as JSON (CMake's file API), read by scripts/check_links.py.
file(WRITE ${CMAKE_BINARY_DIR}/.cmake/api/v1/query/codemodel-v2 "")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(GRASPSCOPE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(GRASPSCOPE_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(GRASPSCOPE_SANITIZE "Build everything with AddressSanitizer and UBSan (own build folder)" OFF)
option(GRASPSCOPE_FUZZ "Build the libFuzzer harnesses in tests/fuzz (clang; implies the sanitizers)" OFF)
# The Python module needs pybind11 and Debian's Python (pybind11-dev, python3-dev,
# python3-numpy): built by default when they are there, so the C++ build never depends on them.
# Debian's /usr/bin/python3 is preferred over another python3 on PATH (pyenv, conda): its
# numpy and pytest are the Debian packages setup.sh installs.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development NumPy QUIET)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(pybind11_FOUND)
  option(GRASPSCOPE_BUILD_PYTHON "Build the Python module (build/python/graspscope)" ON)
else()
  option(GRASPSCOPE_BUILD_PYTHON "Build the Python module (build/python/graspscope)" OFF)
endif()
set(GRASPSCOPE_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH
    "Folder with the shared data (real GraspNet frame, reference fixtures)")

include(cmake/dependencies.cmake)
include(cmake/embed_files.cmake)
include(cmake/warnings.cmake)
include(cmake/sanitizers.cmake)
include(cmake/install.cmake)

add_subdirectory(engine)
add_subdirectory(io)
add_subdirectory(shaders)
add_subdirectory(assets)
add_subdirectory(viewer)
add_subdirectory(app)
if(GRASPSCOPE_BUILD_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "GRASPSCOPE_BUILD_PYTHON needs pybind11-dev, python3-dev and python3-numpy")
  endif()
  add_subdirectory(python)
endif()

graspscope_install_plugins()
# Last: CPack reads every install rule above.
include(CPack)

if(GRASPSCOPE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GRASPSCOPE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(GRASPSCOPE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
