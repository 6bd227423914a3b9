cmake_minimum_required(VERSION 3.22)
# C must be enabled: Debian's VTK 9.1 (pulled in by PCL) calls find_package(MPI COMPONENTS C).
project(graspscope VERSION 0.1.0 LANGUAGES C CXX)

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
set(GRASPSCOPE_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH
    "Folder with the shared data (real GraspNet frame, reference fixtures)")

include(cmake/dependencies.cmake)
include(cmake/embed_files.cmake)
include(cmake/warnings.cmake)

add_subdirectory(engine)
add_subdirectory(io)
add_subdirectory(shaders)
add_subdirectory(assets)
add_subdirectory(viewer)
add_subdirectory(app)

if(GRASPSCOPE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GRASPSCOPE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
