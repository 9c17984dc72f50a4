// The Steiner graph of a triangle mesh for approximate geodesics (Kanai et al. 2000,
// "Approximate shortest path", after Lanthier et al.): nodes are the mesh vertices plus
// k Steiner points on every edge, arcs join two nodes on the boundary of a common face
// (never two points of one edge unless they are neighbours along it), weighted by their
// Euclidean 3D distance. Arcs are enumerated on the fly, nothing is stored per arc.
//
// k = clamp(round(2 len / mean), 1, max_points_per_edge) for an edge of length len
// (max_points_per_edge = 0: no Steiner point, the graph of the mesh's edges),
// where mean is the mean edge length of the ORIGINAL mesh (passed in, so that a refined
// mesh keeps the original density instead of refining forever). Points are spaced
// evenly, t = i / (k + 1) along halfedge(e).
//
// Network edges (blocked) get no Steiner point and no arc along them, so a path in this
// graph can never cross or run along them: crossing becomes a combinatorial fact.
#pragma once

#include <cstdint>
#include <vector>

#include "kernel/mesh.h"

namespace ism {

struct SteinerGraphOptions {
  double mean_edge_length = 0.0;  // 0: the mean edge length of the mesh given
  int max_points_per_edge = 4;
};

struct SteinerGraph {
  const Mesh* mesh = nullptr;
  std::vector<char> blocked_edge;          // by edge index
  std::vector<std::uint32_t> first_node;   // by edge index: first Steiner node id
  std::vector<std::uint8_t> points;        // by edge index: its number of Steiner points
  std::vector<std::uint32_t> node_edge;    // by node id - vertices: the edge of a Steiner node
  std::vector<double> node_t;              // same: parameter along halfedge(edge)
  std::vector<Point_3> node_position;      // by node id (vertices first)

  std::size_t size() const { return node_position.size(); }
  bool is_vertex(std::uint32_t node) const { return node < mesh->number_of_vertices(); }
};

// One arc leaving a node: the node reached, and either the face it crosses (interior
// arc) or the halfedge it runs along (edge arc, face = null).
struct SteinerArc {
  std::uint32_t to;
  Face_index face;
  Halfedge_index along;
};

// \pre mesh is a triangle mesh; blocked_edge is empty or has one entry per edge.
SteinerGraph build_steiner_graph(const Mesh& mesh, const std::vector<char>& blocked_edge,
                                 const SteinerGraphOptions& options = {});

// Calls visit(arc) for every arc leaving `node`, in a deterministic order. A template
// so that Dijkstra's inner loop inlines the visitor.
template <class Visit>
void for_each_arc(const SteinerGraph& graph, std::uint32_t node, Visit&& visit);

double mean_edge_length(const Mesh& mesh);

// ---- implementation ----

template <class Visit>
void for_each_arc(const SteinerGraph& g, std::uint32_t node, Visit&& visit) {
  const Mesh& m = *g.mesh;
  // Steiner nodes of an edge, in order along halfedge(edge), reached through face f.
  const auto edge_nodes = [&g, &visit](Edge_index e, Face_index f) {
    const std::uint32_t first = g.first_node[e.idx()];
    for (std::uint32_t i = 0; i < g.points[e.idx()]; ++i) visit(SteinerArc{first + i, f, Halfedge_index()});
  };
  if (g.is_vertex(node)) {
    const Vertex_index v(node);
    for (Halfedge_index h : CGAL::halfedges_around_source(v, m)) {
      const Edge_index e = m.edge(h);
      if (!g.blocked_edge[e.idx()]) {
        // Along the edge to the nearest node from v.
        const std::uint32_t k = g.points[e.idx()];
        std::uint32_t to = m.target(h).idx();
        if (k > 0) to = m.halfedge(e) == h ? g.first_node[e.idx()] : g.first_node[e.idx()] + k - 1;
        visit(SteinerArc{to, Face_index(), h});
      }
      const Face_index f = m.face(h);
      if (f != Face_index()) edge_nodes(m.edge(m.next(h)), f);
    }
    return;
  }
  const std::uint32_t index = node - static_cast<std::uint32_t>(m.number_of_vertices());
  const Edge_index e(g.node_edge[index]);
  const std::uint32_t local = node - g.first_node[e.idx()];
  const Halfedge_index h = m.halfedge(e);
  const std::uint32_t k = g.points[e.idx()];
  // Neighbours along the edge (never blocked: blocked edges have no Steiner nodes).
  visit(SteinerArc{local == 0 ? m.source(h).idx() : node - 1, Face_index(), m.opposite(h)});
  visit(SteinerArc{local + 1 == k ? m.target(h).idx() : node + 1, Face_index(), h});
  for (Halfedge_index side : {h, m.opposite(h)}) {
    const Face_index f = m.face(side);
    if (f == Face_index()) continue;
    edge_nodes(m.edge(m.next(side)), f);
    visit(SteinerArc{m.target(m.next(side)).idx(), f, Halfedge_index()});
    edge_nodes(m.edge(m.prev(side)), f);
  }
}

}  // namespace ism
