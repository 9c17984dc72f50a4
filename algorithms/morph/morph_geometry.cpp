#include "algorithms/morph/morph_geometry.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <numeric>

namespace ism {

std::vector<double> vertex_area_weights(const MorphMesh& morph) {
  std::vector<double> w(morph.on_a.size(), 0.0);
  for (const Triangle& t : morph.triangles) {
    double area = 0;
    for (const std::vector<Point_3>* shape : {&morph.on_a, &morph.on_b}) {
      const Eigen::Vector3d p = to_eigen((*shape)[t[0]]);
      area += 0.5 * (to_eigen((*shape)[t[1]]) - p).cross(to_eigen((*shape)[t[2]]) - p).norm();
    }
    for (Index v : t) w[v] += area / 6.0;
  }
  return w;
}

FreeVertices pin_one_per_component(std::size_t vertices, const std::vector<std::pair<Index, Index>>& links) {
  std::vector<Index> parent(vertices);
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&parent](Index x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<char> linked(vertices, 0);
  for (const auto& [u, v] : links) {
    linked[u] = linked[v] = 1;
    const Index ru = root(u), rv = root(v);
    if (ru != rv) parent[std::max(ru, rv)] = std::min(ru, rv);  // a component's root is its lowest vertex
  }
  FreeVertices out;
  out.row.assign(vertices, -1);
  for (Index v = 0; v < vertices; ++v) {
    if (!linked[v] || root(v) == v) {
      out.pinned.push_back(v);
    } else {
      out.row[v] = static_cast<long>(out.count++);
    }
  }
  return out;
}

void place_free(const FreeVertices& free, const Eigen::MatrixXd& x, std::vector<Point_3>& frame) {
  for (std::size_t v = 0; v < frame.size(); ++v)
    if (free.row[v] >= 0) frame[v] = to_point(x.row(free.row[v]).transpose());
}

}  // namespace ism
