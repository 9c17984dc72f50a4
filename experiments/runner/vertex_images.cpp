#include "experiments/runner/vertex_images.h"

#include <CGAL/Bbox_3.h>

#include <cmath>

#include "algorithms/morph/morph.h"
#include "kernel/error.h"

namespace ism::experiments {

VertexImages vertex_images(const InterSurfaceMap& map) {
  const std::size_t na = map.mesh_a.points.size(), nb = map.mesh_b.points.size();
  std::vector<char> seen_a(na, 0), seen_b(nb, 0);
  VertexImages images{std::vector<Point_3>(na), std::vector<Point_3>(nb)};
  for (const MapNode& node : map.nodes) {
    if (node.on_a.kind == MapPlace::Kind::vertex) {
      images.of_a_on_b[node.on_a.ids[0]] = place_position(node.on_b, map.mesh_b);
      seen_a[node.on_a.ids[0]] = 1;
    }
    if (node.on_b.kind == MapPlace::Kind::vertex) {
      images.of_b_on_a[node.on_b.ids[0]] = place_position(node.on_a, map.mesh_a);
      seen_b[node.on_b.ids[0]] = 1;
    }
  }
  if (std::find(seen_a.begin(), seen_a.end(), 0) != seen_a.end() || std::find(seen_b.begin(), seen_b.end(), 0) != seen_b.end())
    throw PreconditionError("vertex_images: a vertex of the map's meshes is not a node");
  return images;
}

double bounding_box_diagonal(const std::vector<Point_3>& points) {
  if (points.empty()) return 0;
  const CGAL::Bbox_3 b = CGAL::bbox_3(points.begin(), points.end());
  const double dx = b.xmax() - b.xmin(), dy = b.ymax() - b.ymin(), dz = b.zmax() - b.zmin();
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

}  // namespace ism::experiments
