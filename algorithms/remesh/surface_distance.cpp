#include "algorithms/remesh/surface_distance.h"

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <cmath>

namespace ism {

double symmetric_hausdorff_distance(const Mesh& input, const std::vector<Point_3>& points,
                                    const std::vector<std::vector<Index>>& faces, double spacing) {
  Mesh other;
  std::vector<Vertex_index> v;
  v.reserve(points.size());
  for (const Point_3& p : points) v.push_back(other.add_vertex(p));
  for (const std::vector<Index>& face : faces)
    for (std::size_t k = 1; k + 1 < face.size(); ++k) other.add_face(v[face[0]], v[face[k]], v[face[k + 1]]);
  namespace params = CGAL::parameters;
  return CGAL::Polygon_mesh_processing::approximate_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(
      input, other, params::use_grid_sampling(true).grid_spacing(spacing),
      params::use_grid_sampling(true).grid_spacing(spacing));
}

double bounding_box_diagonal(const Mesh& mesh) {
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(mesh);
  const double dx = box.xmax() - box.xmin(), dy = box.ymax() - box.ymin(), dz = box.zmax() - box.zmin();
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

}  // namespace ism
