#include "algorithms/transfer/transfer.h"

#include <algorithm>
#include <cmath>

#include "kernel/error.h"

namespace ism {

std::vector<double> transfer_vertex_values(const InterSurfaceMap& map, MapSide from, const std::vector<double>& values,
                                           std::size_t stride) {
  const MapMesh& source = from == MapSide::a ? map.mesh_a : map.mesh_b;
  const MapMesh& target = from == MapSide::a ? map.mesh_b : map.mesh_a;
  if (stride == 0 || values.size() != stride * source.points.size())
    throw PreconditionError("transfer_vertex_values: " + std::to_string(values.size()) + " values for " +
                            std::to_string(source.points.size()) + " vertices of stride " + std::to_string(stride));
  std::vector<double> out(stride * target.points.size(), 0.0);
  std::vector<char> done(target.points.size(), 0);
  for (const MapNode& node : map.nodes) {
    const MapPlace& there = from == MapSide::a ? node.on_b : node.on_a;
    const MapPlace& here = from == MapSide::a ? node.on_a : node.on_b;
    if (there.kind != MapPlace::Kind::vertex) continue;
    const WeightedCorners c = weighted_corners(here, source.triangles);
    if (done[there.ids[0]]) throw PreconditionError("transfer_vertex_values: a target vertex is two nodes of the map");
    // Scaled by the largest weight first, so that huge or tiny homogeneous weights
    // neither overflow nor vanish.
    double largest = 0;
    for (int k = 0; k < c.count; ++k) largest = std::max(largest, c.weights[k]);
    double sum = 0;
    for (int k = 0; k < c.count; ++k) sum += c.weights[k] / largest;
    double* row = &out[stride * there.ids[0]];
    for (int k = 0; k < c.count; ++k) {
      const double w = c.weights[k] / largest / sum;
      for (std::size_t j = 0; j < stride; ++j) row[j] += w * values[stride * c.vertices[k] + j];
    }
    done[there.ids[0]] = 1;
  }
  if (std::find(done.begin(), done.end(), 0) != done.end())
    throw PreconditionError("transfer_vertex_values: a target vertex is not a node of the map");
  return out;
}

std::vector<double> vertex_normals(const MapMesh& mesh) {
  std::vector<double> n(3 * mesh.points.size(), 0.0);
  for (const Triangle& t : mesh.triangles) {
    // The cross product's length is twice the area: area weighting for free.
    const Vector_3 face = CGAL::cross_product(mesh.points[t[1]] - mesh.points[t[0]], mesh.points[t[2]] - mesh.points[t[0]]);
    for (Index v : t) {
      n[3 * v] += face.x();
      n[3 * v + 1] += face.y();
      n[3 * v + 2] += face.z();
    }
  }
  for (std::size_t v = 0; v < mesh.points.size(); ++v) {
    const double length = std::sqrt(n[3 * v] * n[3 * v] + n[3 * v + 1] * n[3 * v + 1] + n[3 * v + 2] * n[3 * v + 2]);
    if (length > 0)
      for (int c = 0; c < 3; ++c) n[3 * v + c] /= length;
  }
  return n;
}

std::vector<double> position_colors(const MapMesh& mesh) { return position_colors(mesh, mesh.points); }

std::vector<double> position_colors(const MapMesh& mesh, const std::vector<Point_3>& points) {
  std::array<double, 3> low{0, 0, 0}, high{0, 0, 0};
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
    for (int c = 0; c < 3; ++c) {
      const double x = mesh.points[v][c];
      low[c] = v == 0 ? x : std::min(low[c], x);
      high[c] = v == 0 ? x : std::max(high[c], x);
    }
  std::vector<double> colors;
  colors.reserve(3 * points.size());
  for (const Point_3& p : points)
    for (int c = 0; c < 3; ++c) colors.push_back(high[c] > low[c] ? (p[c] - low[c]) / (high[c] - low[c]) : 0.5);
  return colors;
}

}  // namespace ism
