#include "algorithms/remesh/semiregular_remesh.h"

#include "algorithms/remesh/sphere_locator.h"
#include "algorithms/remesh/torus_raster.h"
#include "kernel/error.h"

namespace ism {

Remesh remesh_over_polyhedron(const Mesh& mesh, const std::vector<Point_3>& sphere_xyz, BaseDomain domain,
                              int level) {
  if (level < 0 || level > 12) throw PreconditionError("remesh level " + std::to_string(level) + " is not in 0..12");
  const PolyhedronDomain d = subdivide(base_polyhedron(domain), level);
  SphereLocator locator(mesh, sphere_xyz);
  Remesh r;
  r.points.reserve(d.points.size());
  // The domain's points are directions from its centre, the origin: the locator needs
  // no projection onto the sphere.
  for (const Point_3& p : d.points) r.points.push_back(sample_position(mesh, locator.locate(p)));
  r.triangles = d.triangles;
  return r;
}

Remesh remesh_over_torus(const Mesh& mesh, const TorusChart& chart, int level) {
  if (level < 0 || level > 12) throw PreconditionError("remesh level " + std::to_string(level) + " is not in 0..12");
  const std::size_t m = std::size_t{3} << level;
  Remesh r;
  for (const SurfaceSample& s : sample_flat_torus(mesh, chart, m)) r.points.push_back(sample_position(mesh, s));
  r.triangles = torus_grid_triangles(m);
  return r;
}

}  // namespace ism
