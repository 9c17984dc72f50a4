#include "algorithms/morph/interpolation_mesh.h"

#include "algorithms/map/map_from_overlay.h"
#include "algorithms/morph/morph.h"
#include "kernel/error.h"

namespace ism {

InterpolationMesh interpolation_mesh(const InterSurfaceMap& map, const std::vector<std::uint32_t>& node_of,
                                     std::size_t centroids) {
  // Vertex i is tessellation node i unless two nodes rounded to one point.
  for (std::size_t i = 0; i < node_of.size(); ++i)
    if (node_of[i] != i) throw PreconditionError("interpolation mesh: two overlay nodes round to the same point");
  MorphMesh morph = morph_mesh(map);
  return {std::move(morph.on_a), std::move(morph.on_b), std::move(morph.triangles), centroids};
}

namespace {

// One construction for both domains: the overlay as a map of the two meshes
// (map_from_overlay.h), whose morph mesh is the interpolation mesh.
InterpolationMesh interpolation_of(const MutualTessellation& m, OverlayDomain domain, const Mesh& mesh_a,
                                   const Mesh& mesh_b) {
  std::size_t centroids = 0;
  std::vector<std::uint32_t> node_of;
  const InterSurfaceMap map = map_from_overlay(m, domain, mesh_a, mesh_b, "{}", &centroids, &node_of);
  return interpolation_mesh(map, node_of, centroids);
}

}  // namespace

InterpolationMesh interpolation_mesh(const MutualTessellation& m, const Mesh& mesh_a, const Mesh& mesh_b) {
  return interpolation_of(m, OverlayDomain::planar, mesh_a, mesh_b);
}

InterpolationMesh sphere_interpolation_mesh(const MutualTessellation& m, const Mesh& mesh_a, const Mesh& mesh_b) {
  return interpolation_of(m, OverlayDomain::sphere, mesh_a, mesh_b);
}

}  // namespace ism
