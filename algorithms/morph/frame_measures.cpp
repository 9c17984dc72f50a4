#include "algorithms/morph/frame_measures.h"

#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <utility>

#include "kernel/mesh.h"

namespace ism {
namespace {

bool every_edge_twice(const std::vector<Triangle>& triangles) {
  std::vector<std::pair<Index, Index>> edges;
  edges.reserve(3 * triangles.size());
  for (const Triangle& t : triangles)
    for (int k = 0; k < 3; ++k) edges.emplace_back(std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]));
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i != 2) return false;
    i = j;
  }
  return !edges.empty();
}

// Counts intersecting pairs without storing them.
struct CountingIterator {
  using iterator_category = std::output_iterator_tag;
  using value_type = void;
  using difference_type = std::ptrdiff_t;
  using pointer = void;
  using reference = void;
  std::size_t* count;
  CountingIterator& operator*() { return *this; }
  CountingIterator& operator++() { return *this; }
  CountingIterator operator++(int) { return *this; }
  template <class T>
  CountingIterator& operator=(const T&) {
    ++*count;
    return *this;
  }
};

}  // namespace

FrameMeasures measure_frame(const std::vector<Point_3>& points, const std::vector<Triangle>& triangles,
                            bool intersections) {
  FrameMeasures out;
  for (const Triangle& t : triangles) {
    const Vector_3 u = points[t[1]] - points[t[0]], v = points[t[2]] - points[t[0]];
    out.area += 0.5 * std::sqrt(CGAL::cross_product(u, v).squared_length());
    const Vector_3 p0 = points[t[0]] - CGAL::ORIGIN, p1 = points[t[1]] - CGAL::ORIGIN, p2 = points[t[2]] - CGAL::ORIGIN;
    out.volume += CGAL::scalar_product(p0, CGAL::cross_product(p1, p2)) / 6.0;
  }
  out.closed = every_edge_twice(triangles);
  if (!intersections) return out;
  Mesh mesh;
  for (const Point_3& p : points) mesh.add_vertex(p);
  std::vector<Face_index> checked;
  for (const Triangle& t : triangles) {
    const Face_index f = mesh.add_face(Vertex_index(t[0]), Vertex_index(t[1]), Vertex_index(t[2]));
    if (f == Mesh::null_face()) throw std::logic_error("measure_frame: the morph mesh is not a manifold");
    if (CGAL::collinear(points[t[0]], points[t[1]], points[t[2]])) {
      ++out.degenerate_triangles;
    } else {
      checked.push_back(f);
    }
  }
  CGAL::Polygon_mesh_processing::self_intersections(checked, mesh, CountingIterator{&out.self_intersections});
  return out;
}

}  // namespace ism
