// Arcs are generated from the halfedge structure when Dijkstra asks for them (the
// template in the header): storing them would cost ~100 arcs per face on meshes that
// are refined after every path.
#include "algorithms/geodesic/steiner_graph.h"

#include <algorithm>
#include <cmath>

namespace ism {

double mean_edge_length(const Mesh& mesh) {
  double sum = 0.0;
  std::size_t n = 0;
  for (Edge_index e : mesh.edges()) {
    const Halfedge_index h = mesh.halfedge(e);
    sum += std::sqrt(CGAL::squared_distance(mesh.point(mesh.source(h)), mesh.point(mesh.target(h))));
    ++n;
  }
  return n == 0 ? 1.0 : sum / static_cast<double>(n);
}

SteinerGraph build_steiner_graph(const Mesh& mesh, const std::vector<char>& blocked_edge,
                                 const SteinerGraphOptions& options) {
  SteinerGraph g;
  g.mesh = &mesh;
  g.blocked_edge = blocked_edge;
  g.blocked_edge.resize(mesh.number_of_edges(), 0);
  const double mean = options.mean_edge_length > 0.0 ? options.mean_edge_length : mean_edge_length(mesh);
  const std::size_t nv = mesh.number_of_vertices();
  g.node_position.reserve(nv + 2 * mesh.number_of_edges());
  for (Vertex_index v : mesh.vertices()) g.node_position.push_back(mesh.point(v));
  g.first_node.assign(mesh.number_of_edges(), 0);
  g.points.assign(mesh.number_of_edges(), 0);
  for (Edge_index e : mesh.edges()) {
    g.first_node[e.idx()] = static_cast<std::uint32_t>(g.node_position.size());
    if (g.blocked_edge[e.idx()]) continue;
    const Halfedge_index h = mesh.halfedge(e);
    const Point_3& a = mesh.point(mesh.source(h));
    const Point_3& b = mesh.point(mesh.target(h));
    const double len = std::sqrt(CGAL::squared_distance(a, b));
    const int most = std::max(0, options.max_points_per_edge);
    const int k = std::clamp(static_cast<int>(std::lround(2.0 * len / mean)), std::min(1, most), most);
    g.points[e.idx()] = static_cast<std::uint8_t>(k);
    for (int i = 1; i <= k; ++i) {
      const double t = static_cast<double>(i) / (k + 1);
      g.node_edge.push_back(e.idx());
      g.node_t.push_back(t);
      g.node_position.push_back(a + t * (b - a));
    }
  }
  return g;
}

}  // namespace ism
