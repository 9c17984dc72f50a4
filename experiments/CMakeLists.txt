# experiments: the `ism` command-line driver, benchmarks and experiment runners.
# Nothing here feeds back into the libraries.

# Pictures of maps and morphs (ism picture, the demo): a small software rasterizer.
add_library(ism_picture STATIC
  picture/render_mesh.cpp
  picture/map_picture.cpp
)
target_link_libraries(ism_picture PUBLIC ism_pipeline PRIVATE ism_warnings)

# The programs' allocator settings (support/process_memory.h).
add_library(ism_process_memory STATIC support/process_memory.cpp)
target_link_libraries(ism_process_memory PRIVATE ism_warnings)
target_include_directories(ism_process_memory PUBLIC ${PROJECT_SOURCE_DIR})

# The programs' command-line parsing and error reporting (support/command_line.h).
add_library(ism_command_line STATIC support/command_line.cpp)
target_link_libraries(ism_command_line PUBLIC ism_kernel CLI11::CLI11 PRIVATE nlohmann_json::nlohmann_json ism_warnings)

add_executable(ism
  cli/main.cpp
  cli/certificate_json.cpp
  cli/feature_options.cpp
  cli/output_guard.cpp
  cli/value_rows.cpp
  cli/command_info.cpp
  cli/command_overlay.cpp
  cli/command_param.cpp
  cli/command_partition.cpp
  cli/command_map.cpp
  cli/command_morph.cpp
  cli/command_certify.cpp
  cli/command_transfer.cpp
  cli/command_convert.cpp
  cli/command_space.cpp
  cli/command_picture.cpp
  cli/base_domain_input.cpp
  cli/command_remesh.cpp
  cli/command_geometry_image.cpp
)
target_link_libraries(ism PRIVATE ism_pipeline ism_picture CLI11::CLI11 nlohmann_json::nlohmann_json ism_process_memory ism_command_line ism_warnings)
# `B/ism` for any build folder B.
set_target_properties(ism PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The version the results record: `git describe`, regenerated at every build.
set(ISM_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
add_custom_target(ism_version_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${ISM_GENERATED_DIR}/ism_version.h
          -P ${PROJECT_SOURCE_DIR}/cmake/ism_version.cmake
  BYPRODUCTS ${ISM_GENERATED_DIR}/ism_version.h
  COMMENT "ISM version from git describe")

# `ism_experiments MANIFEST --out DIR`: one results table over many pairs (docs/experiments.md).
# The stress suite (docs/stress.md): modified copies, their ground truth (read by the
# runner too) and automatic features. CGAL's remeshing and simplification templates
# stay in one unit.
add_library(ism_stress_lib STATIC
  stress/ground_truth.cpp
  stress/stress_copies.cpp
  stress/stress_copies_cgal.cpp
  stress/closest_point_truth.cpp
  stress/feature_choice.cpp
)
target_link_libraries(ism_stress_lib PUBLIC ism_pipeline PRIVATE ism_warnings)

add_executable(ism_experiments
  runner/main.cpp
  runner/manifest.cpp
  runner/vertex_images.cpp
  runner/truth_error.cpp
  runner/landmark_error.cpp
  runner/provenance.cpp
  runner/results.cpp
  runner/plots.cpp
)
add_dependencies(ism_experiments ism_version_header)
target_include_directories(ism_experiments PRIVATE ${ISM_GENERATED_DIR})
target_link_libraries(ism_experiments PRIVATE ism_pipeline ism_stress_lib CLI11::CLI11 nlohmann_json::nlohmann_json ism_process_memory ism_command_line ism_warnings)
target_compile_definitions(ism_experiments PRIVATE ISM_SHARED_DIR="${ISM_SHARED_DIR}" ISM_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
                          ISM_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/experiments/plots/plot_results.py")
set_target_properties(ism_experiments PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# `ism_stress MESHES --out DIR`: modified copies with ground truth and their manifest.
add_executable(ism_stress
  stress/main.cpp
  runner/manifest.cpp
  runner/results.cpp
)
target_link_libraries(ism_stress PRIVATE ism_pipeline ism_stress_lib CLI11::CLI11 nlohmann_json::nlohmann_json ism_process_memory ism_command_line ism_warnings)
target_compile_definitions(ism_stress PRIVATE ISM_SHARED_DIR="${ISM_SHARED_DIR}")
set_target_properties(ism_stress PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Benchmarks (Google Benchmark): ratios against CGAL measured in one run.
option(ISM_BUILD_BENCHMARKS "Build the benchmarks in experiments/bench" ON)
if(ISM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(ism_bench_param bench/bench_parameterization.cpp)
  add_executable(ism_bench_overlay bench/bench_overlay.cpp)
  add_executable(ism_bench_certify bench/bench_certify.cpp)
  add_executable(ism_bench_ism bench/bench_ism.cpp)
  add_executable(ism_bench_map_file bench/bench_map_file.cpp)
  add_executable(ism_bench_geodesic bench/bench_geodesic.cpp)
  add_executable(ism_bench_morph bench/bench_morph.cpp)
  add_executable(ism_bench_map_build bench/bench_map_build.cpp)
  add_executable(ism_bench_partition bench/bench_partition.cpp)
  foreach(bench ism_bench_param ism_bench_overlay ism_bench_certify ism_bench_ism ism_bench_map_file ism_bench_geodesic
          ism_bench_morph ism_bench_map_build ism_bench_partition)
    target_link_libraries(${bench} PRIVATE ism_pipeline benchmark::benchmark ism_process_memory ism_warnings)
    target_compile_definitions(${bench} PRIVATE ISM_SHARED_DIR="${ISM_SHARED_DIR}" ISM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    set_target_properties(${bench} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  endforeach()
  # The overlay benchmark also times the `ism overlay` command end to end.
  target_compile_definitions(ism_bench_overlay PRIVATE ISM_BINARY="$<TARGET_FILE:ism>")
  add_dependencies(ism_bench_overlay ism)
endif()
