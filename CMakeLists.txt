cmake_minimum_required(VERSION 3.20)
project(ism VERSION 0.1.0 DESCRIPTION "Certified inter-surface maps and mesh morphing" LANGUAGES CXX)

# Release by default: without a build type there is no -O and CGAL keeps its
# (slow) assertions on.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(ISM_CCACHE ccache)
if(ISM_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${ISM_CCACHE}")
endif()

# CTest before CGAL: CGAL's config sets BUILD_TESTING OFF otherwise.
include(CTest)

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(TinyGLTF 2.7 REQUIRED)
find_package(PNG REQUIRED)

# Real meshes for tests and benchmarks live beside the checkout, never in it.
set(ISM_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder with data/meshes and papers")
get_filename_component(ISM_SHARED_DIR "${ISM_SHARED_DIR}" ABSOLUTE)
if(BUILD_TESTING AND NOT EXISTS "${ISM_SHARED_DIR}/data/meshes/MANIFEST.md")
  message(WARNING "ISM_SHARED_DIR=${ISM_SHARED_DIR} has no data/meshes/MANIFEST.md: "
                  "the tests on real meshes will fail. Set -DISM_SHARED_DIR=/path/to/shared.")
endif()

# Warnings for the project's own code only.
add_library(ism_warnings INTERFACE)
target_compile_options(ism_warnings INTERFACE -Wall -Wextra -Wpedantic)

add_subdirectory(kernel)
add_subdirectory(algorithms)
add_subdirectory(validation)
add_subdirectory(algorithms/pipeline)
add_subdirectory(experiments)

if(BUILD_TESTING)
  find_package(Catch2 2 REQUIRED)
  add_subdirectory(tests)
endif()
