// Arcs are generated from the halfedge structure when Dijkstra asks for them: storing
// them would cost ~100 arcs per face on meshes that are refined after every path.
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
    const int k = std::clamp(static_cast<int>(std::lround(2.0 * len / mean)), 1, std::max(1, options.max_points_per_edge));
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

namespace {

// Steiner nodes of an edge, in order along halfedge(edge).
void visit_edge_nodes(const SteinerGraph& g, Edge_index e, Face_index f,
                      const std::function<void(const SteinerArc&)>& visit) {
  const std::uint32_t first = g.first_node[e.idx()];
  for (std::uint32_t i = 0; i < g.points[e.idx()]; ++i) visit({first + i, f, Halfedge_index()});
}

}  // namespace

void for_each_arc(const SteinerGraph& g, std::uint32_t node, const std::function<void(const SteinerArc&)>& visit) {
  const Mesh& m = *g.mesh;
  if (g.is_vertex(node)) {
    const Vertex_index v(node);
    for (Halfedge_index h : CGAL::halfedges_around_source(v, m)) {
      const Edge_index e = m.edge(h);
      if (!g.blocked_edge[e.idx()]) {
        // Along the edge to the nearest node from v.
        const std::uint32_t k = g.points[e.idx()];
        std::uint32_t to = m.target(h).idx();
        if (k > 0) to = m.halfedge(e) == h ? g.first_node[e.idx()] : g.first_node[e.idx()] + k - 1;
        visit({to, Face_index(), h});
      }
      const Face_index f = m.face(h);
      if (f != Face_index()) visit_edge_nodes(g, m.edge(m.next(h)), f, visit);
    }
    return;
  }
  const std::uint32_t local = node - g.first_node[g.node_edge[node - m.number_of_vertices()]];
  const Edge_index e(g.node_edge[node - m.number_of_vertices()]);
  const Halfedge_index h = m.halfedge(e);
  const std::uint32_t k = g.points[e.idx()];
  // Neighbours along the edge (the edge is never blocked: blocked edges have no nodes).
  visit({local == 0 ? m.source(h).idx() : node - 1, Face_index(), m.opposite(h)});
  visit({local + 1 == k ? m.target(h).idx() : node + 1, Face_index(), h});
  for (Halfedge_index side : {h, m.opposite(h)}) {
    const Face_index f = m.face(side);
    if (f == Face_index()) continue;
    visit_edge_nodes(g, m.edge(m.next(side)), f, visit);
    visit({m.target(m.next(side)).idx(), f, Halfedge_index()});
    visit_edge_nodes(g, m.edge(m.prev(side)), f, visit);
  }
}

}  // namespace ism
