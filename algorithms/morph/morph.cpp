#include "algorithms/morph/morph.h"

#include "kernel/error.h"
#include "kernel/rounded_mean.h"
#include "kernel/run_both.h"

namespace ism {

Point_3 place_position(const MapPlace& place, const MapMesh& mesh) {
  if (place.kind == MapPlace::Kind::vertex) return mesh.points.at(place.ids[0]);
  const WeightedCorners c = weighted_corners(place, mesh.triangles);
  std::array<std::array<double, 3>, 3> coordinate{};  // by axis, then corner
  for (int k = 0; k < c.count; ++k) {
    const Point_3& p = mesh.points.at(c.vertices[k]);
    for (int axis = 0; axis < 3; ++axis) coordinate[axis][k] = p[axis];
  }
  return {rounded_weighted_mean(c.weights, coordinate[0], c.count),
          rounded_weighted_mean(c.weights, coordinate[1], c.count),
          rounded_weighted_mean(c.weights, coordinate[2], c.count)};
}

MorphMesh morph_mesh(const InterSurfaceMap& map) {
  MorphMesh out;
  // The two shapes are independent (each node's point on one mesh), so B's is rounded
  // on a second thread when there is enough of it: every point is the same either way.
  run_both(
      map.nodes.size(),
      [&] {
        out.on_a.reserve(map.nodes.size());
        for (const MapNode& node : map.nodes) out.on_a.push_back(place_position(node.on_a, map.mesh_a));
      },
      [&] {
        out.on_b.reserve(map.nodes.size());
        for (const MapNode& node : map.nodes) out.on_b.push_back(place_position(node.on_b, map.mesh_b));
      });
  for (std::size_t c = 0; c < map.cell_count(); ++c) {
    const std::uint32_t begin = map.cell_offsets[c], end = map.cell_offsets[c + 1];
    for (std::uint32_t k = begin + 1; k + 1 < end; ++k)
      out.triangles.push_back({map.cell_nodes[begin], map.cell_nodes[k], map.cell_nodes[k + 1]});
  }
  return out;
}

std::vector<Point_3> morph_frame(const MorphMesh& morph, double t) {
  if (!(t >= 0.0 && t <= 1.0)) throw PreconditionError("morph_frame: t must lie in [0, 1]");
  if (t == 0.0) return morph.on_a;
  if (t == 1.0) return morph.on_b;
  std::vector<Point_3> frame;
  frame.reserve(morph.on_a.size());
  const double s = 1.0 - t;
  for (std::size_t i = 0; i < morph.on_a.size(); ++i) {
    const Point_3 &a = morph.on_a[i], &b = morph.on_b[i];
    frame.emplace_back(s * a.x() + t * b.x(), s * a.y() + t * b.y(), s * a.z() + t * b.z());
  }
  return frame;
}

}  // namespace ism
