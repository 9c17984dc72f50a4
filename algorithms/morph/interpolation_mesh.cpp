#include "algorithms/morph/interpolation_mesh.h"

#include "algorithms/map/map_from_overlay.h"
#include "algorithms/morph/morph.h"
#include "kernel/error.h"

namespace ism {
namespace {

// One construction for both domains: the overlay as a map of the two meshes
// (map_from_overlay.h), whose morph mesh is the interpolation mesh.
InterpolationMesh interpolation_of(const MutualTessellation& m, OverlayDomain domain, const Mesh& mesh_a,
                                   const Mesh& mesh_b) {
  MapBuilder builder(mesh_points(mesh_a), mesh_triangles(mesh_a), mesh_points(mesh_b), mesh_triangles(mesh_b));
  const std::vector<std::uint32_t> index =
      add_overlay(builder, m, domain, mesh_a, identity_refinement(mesh_a), mesh_b, identity_refinement(mesh_b));
  // Vertex i is tessellation node i unless two nodes rounded to one point.
  for (std::size_t i = 0; i < index.size(); ++i)
    if (index[i] != i) throw PreconditionError("interpolation mesh: two overlay nodes round to the same point");
  const InterSurfaceMap map = builder.finish("{}");
  MorphMesh morph = morph_mesh(map);
  return {std::move(morph.on_a), std::move(morph.on_b), std::move(morph.triangles), builder.centroid_splits()};
}

}  // namespace

InterpolationMesh interpolation_mesh(const MutualTessellation& m, const Mesh& mesh_a, const Mesh& mesh_b) {
  return interpolation_of(m, OverlayDomain::planar, mesh_a, mesh_b);
}

InterpolationMesh sphere_interpolation_mesh(const MutualTessellation& m, const Mesh& mesh_a, const Mesh& mesh_b) {
  return interpolation_of(m, OverlayDomain::sphere, mesh_a, mesh_b);
}

}  // namespace ism
