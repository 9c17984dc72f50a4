# algorithms: parameterization, overlay, partition, ism, morph, transfer.
# Depends on kernel only.
add_library(ism_algorithms STATIC
  geodesic/shortest_path.cpp
  geodesic/steiner_graph.cpp
  ism/coarse_to_fine.cpp
  ism/constrained_simplification.cpp
  ism/progressive_mesh.cpp
  map/map_builder.cpp
  map/map_from_overlay.cpp
  map/stretch.cpp
  map/tile_map.cpp
  morph/interpolation_mesh.cpp
  morph/laplacian_path.cpp
  morph/arap_path.cpp
  morph/frame_measures.cpp
  morph/morph.cpp
  morph/morph_geometry.cpp
  morph/polar_decomposition.cpp
  morph/polar_path.cpp
  morph/shape_space.cpp
  morph/vertex_paths.cpp
  overlay/boundary_merge.cpp
  overlay/overlay.cpp
  overlay/segment_trace.cpp
  parameterization/area_preserving.cpp
  parameterization/boundary_map.cpp
  parameterization/disk_map.cpp
  parameterization/linear_map.cpp
  parameterization/simplification_embedding.cpp
  parameterization/sphere_map.cpp
  parameterization/star_kernel.cpp
  parameterization/star_point.cpp
  parameterization/untangle.cpp
  parameterization/weights.cpp
  partition/consistent_partition.cpp
  partition/feature_input.cpp
  partition/path_network.cpp
  partition/refined_mesh.cpp
  transfer/transfer.cpp
)
target_link_libraries(ism_algorithms PUBLIC ism_kernel Eigen3::Eigen PRIVATE ism_warnings)
