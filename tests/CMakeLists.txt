add_executable(ism_tests
  manifest.cpp
  kernel/test_predicates.cpp
  kernel/test_rounded_mean.cpp
  kernel/test_bounded_real.cpp
  kernel/test_key_index_map.cpp
  kernel/test_run_both.cpp
  kernel/test_pass_team.cpp
  kernel/test_mesh_io.cpp
  kernel/test_topology.cpp
  kernel/test_manifest.cpp
  kernel/test_mesh.cpp
  kernel/test_map_file.cpp
  kernel/test_map_file_binary.cpp
  kernel/test_map_place.cpp
  kernel/test_write_gltf_morph.cpp
  algorithms/parameterization/test_disk_map.cpp
  algorithms/parameterization/test_sphere_map.cpp
  algorithms/parameterization/test_torus_map.cpp
  algorithms/parameterization/test_sphere_stretch.cpp
  algorithms/remesh/test_remesh.cpp
  algorithms/parameterization/test_cgal_parameterization.cpp
  algorithms/overlay/test_planar_overlay.cpp
  algorithms/overlay/test_sphere_overlay.cpp
  algorithms/map/test_map_from_overlay.cpp
  algorithms/map/test_tile_map.cpp
  algorithms/map/test_same_triangulation.cpp
  algorithms/map/test_filtered_places.cpp
  algorithms/map/test_map_hashes.cpp
  algorithms/pipeline/test_path_order_choice.cpp
  validation/test_embedding_certificate.cpp
  algorithms/partition/test_partition.cpp
  algorithms/partition/test_refined_mesh.cpp
  validation/test_map_certificate.cpp
  validation/test_partition_certificate.cpp
  validation/test_chart_certificate.cpp
  algorithms/map/test_stretch.cpp
  algorithms/ism/test_constrained_simplification.cpp
  algorithms/ism/test_coarse_to_fine.cpp
  algorithms/ism/test_map_relaxation.cpp
  algorithms/ism/test_path_refinement.cpp
  algorithms/ism/test_piece_metric.cpp
  algorithms/geodesic/test_path_shortening.cpp
  algorithms/geodesic/test_shortest_path.cpp
  algorithms/transfer/test_transfer.cpp
  algorithms/transfer/test_texture_transfer.cpp
  algorithms/morph/test_morph.cpp
  algorithms/morph/test_vertex_paths.cpp
  algorithms/morph/test_shape_space.cpp
  experiments/test_map_picture.cpp
  experiments/test_stress_copies.cpp
  experiments/test_stress_findings.cpp
)
target_link_libraries(ism_tests PRIVATE ism_pipeline ism_picture ism_stress_lib TinyGLTF::TinyGLTF PNG::PNG Catch2::Catch2WithMain ism_warnings)
target_compile_definitions(ism_tests PRIVATE
  ISM_SHARED_DIR="${ISM_SHARED_DIR}"
  ISM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

include(Catch)
catch_discover_tests(ism_tests)

# Command-line behaviour: exit codes and one-line errors on the malformed corpus.
add_test(NAME cli.malformed_inputs
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/malformed_inputs.sh $<TARGET_FILE:ism>
          ${CMAKE_CURRENT_SOURCE_DIR}/data/malformed)
add_test(NAME cli.info_and_help
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/info_and_help.sh $<TARGET_FILE:ism>
          ${PROJECT_SOURCE_DIR}/data/meshes)
add_test(NAME cli.space
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/space.sh $<TARGET_FILE:ism> ${PROJECT_SOURCE_DIR}/data/meshes)
add_test(NAME cli.param
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/param.sh $<TARGET_FILE:ism> ${ISM_SHARED_DIR})
if(TARGET ism_bench_param)
  # Keeps the benchmark building and running; it asserts nothing about speed.
  add_test(NAME bench.param_smoke
    COMMAND ism_bench_param --benchmark_filter=alligator --benchmark_min_time=0.01)
endif()
if(TARGET ism_bench_geodesic)
  add_test(NAME bench.geodesic_smoke
    COMMAND ism_bench_geodesic --benchmark_filter=bunny --benchmark_min_time=0.01)
endif()
if(TARGET ism_bench_morph)
  # Also the bit-for-bit check of the rounded positions against rationals on a real map.
  add_test(NAME bench.morph_smoke COMMAND ism_bench_morph --benchmark_min_time=0.01)
endif()
if(TARGET ism_bench_map_file)
  add_test(NAME bench.map_file_smoke
    COMMAND ism_bench_map_file --benchmark_filter=grid --benchmark_min_time=0.01)
endif()
if(TARGET ism_bench_map_build)
  # Also the byte-for-byte check of the filtered map against the exact path's.
  add_test(NAME bench.map_build_smoke
    COMMAND ism_bench_map_build --benchmark_filter=bob_donut)
endif()
if(TARGET ism_bench_certify)
  add_test(NAME bench.certify_smoke
    COMMAND ism_bench_certify --benchmark_filter=elephant --benchmark_min_time=0.01)
endif()
add_test(NAME cli.overlay
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/overlay.sh $<TARGET_FILE:ism> ${ISM_SHARED_DIR})
add_test(NAME cli.partition
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/partition.sh $<TARGET_FILE:ism> ${ISM_SHARED_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/data)
add_test(NAME cli.remesh
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/remesh.sh $<TARGET_FILE:ism> ${ISM_SHARED_DIR})
add_test(NAME cli.picture
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/picture.sh $<TARGET_FILE:ism> ${CMAKE_CURRENT_SOURCE_DIR}/data)
add_test(NAME cli.map
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/map.sh $<TARGET_FILE:ism> ${ISM_SHARED_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/data)
if(TARGET ism_experiments)
  add_test(NAME cli.experiments
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/experiments.sh $<TARGET_FILE:ism_experiments> ${ISM_SHARED_DIR}
            ${CMAKE_CURRENT_SOURCE_DIR}/data ${PROJECT_SOURCE_DIR}/data/meshes)
  add_test(NAME cli.stress
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/stress.sh $<TARGET_FILE:ism_stress> $<TARGET_FILE:ism_experiments>
            ${ISM_SHARED_DIR})
  # The Snakemake workflow (scripts/install-deps.sh installs Debian's snakemake).
  find_program(SNAKEMAKE snakemake)
  if(SNAKEMAKE)
    add_test(NAME cli.workflow
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/workflow.sh $<TARGET_FILE:ism_experiments> ${ISM_SHARED_DIR}
              ${CMAKE_CURRENT_SOURCE_DIR}/data ${PROJECT_SOURCE_DIR}/data/meshes
              ${PROJECT_SOURCE_DIR}/experiments/workflow/Snakefile ${PROJECT_SOURCE_DIR}/experiments/pairs.manifest)
  else()
    message(WARNING "snakemake not found: the workflow test cli.workflow is not built (run scripts/install-deps.sh)")
  endif()
endif()
