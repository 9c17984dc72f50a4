#include "kernel/topology.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <string>
#include <tuple>

#include "kernel/predicates.h"

namespace ism {
namespace {

class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  std::size_t find(std::size_t a) {
    while (parent_[a] != a) a = parent_[a] = parent_[parent_[a]];
    return a;
  }
  void unite(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);  // root = smallest: deterministic
  }

 private:
  std::vector<std::size_t> parent_;
};

// One use of an undirected edge by a triangle: (lo, hi) plus direction and triangle.
struct EdgeUse {
  Index lo, hi;
  std::size_t triangle;
  bool forward;  // the triangle traverses lo -> hi
  bool operator<(const EdgeUse& o) const {
    return std::tie(lo, hi, triangle) < std::tie(o.lo, o.hi, o.triangle);
  }
};

// Every edge use, in the order of EdgeUse::operator<. Bucketed by the lower vertex
// with a counting sort (filled in triangle order), then each short bucket sorted:
// the global sort of 3F uses was most of reading a mesh's topology. \pre every
// corner is below n_vertices.
std::vector<EdgeUse> edge_uses(const std::vector<Triangle>& triangles, std::size_t n_vertices) {
  const auto each_use = [&](auto&& visit) {
    for (std::size_t t = 0; t < triangles.size(); ++t)
      for (int k = 0; k < 3; ++k) {
        const Index a = triangles[t][k], b = triangles[t][k == 2 ? 0 : k + 1];
        visit(EdgeUse{std::min(a, b), std::max(a, b), t, a < b});
      }
  };
  std::vector<std::size_t> next(n_vertices + 1, 0);  // bucket starts, then (after filling) ends
  each_use([&](const EdgeUse& u) { ++next[u.lo + 1]; });
  for (std::size_t v = 0; v < n_vertices; ++v) next[v + 1] += next[v];
  std::vector<EdgeUse> uses(3 * triangles.size());
  each_use([&](const EdgeUse& u) { uses[next[u.lo]++] = u; });
  for (std::size_t v = 0; v < n_vertices; ++v) std::sort(uses.begin() + (v == 0 ? 0 : next[v - 1]), uses.begin() + next[v]);
  return uses;
}

// Position of vertex v among triangle t's corners.
int corner_of(const Triangle& t, Index v) { return t[0] == v ? 0 : (t[1] == v ? 1 : 2); }

}  // namespace

bool TopologyReport::orientable() const {
  return std::all_of(components.begin(), components.end(),
                     [](const ComponentTopology& c) { return c.orientable; });
}

std::optional<long long> TopologyReport::genus() const {
  long long total = 0;
  for (const ComponentTopology& c : components) {
    if (!c.genus) return std::nullopt;
    total += *c.genus;
  }
  return total;
}

std::vector<std::string> TopologyReport::mapping_problems() const {
  std::vector<std::string> problems;
  if (components.size() != 1) problems.push_back(std::to_string(components.size()) + " connected components (need 1)");
  if (!non_manifold_edges.empty()) problems.push_back(std::to_string(non_manifold_edges.size()) + " non-manifold edges");
  if (!non_manifold_vertices.empty()) problems.push_back(std::to_string(non_manifold_vertices.size()) + " non-manifold vertices");
  if (!orientable()) problems.push_back("not orientable");
  else if (inconsistently_oriented_edges > 0) problems.push_back(std::to_string(inconsistently_oriented_edges) + " inconsistently oriented edges");
  if (!duplicate_faces.empty()) problems.push_back(std::to_string(duplicate_faces.size()) + " duplicate faces");
  if (!degenerate_faces.empty()) problems.push_back(std::to_string(degenerate_faces.size()) + " degenerate faces");
  return problems;
}

TopologyReport analyze_topology(const TriangleSoup& soup) {
  const std::vector<Triangle>& triangles = soup.triangles;
  const std::size_t n_vertices = soup.points.size();
  TopologyReport report;
  report.vertices = n_vertices;
  report.faces = triangles.size();

  // Vertex use and components (through shared vertices).
  std::vector<bool> referenced(n_vertices, false);
  DisjointSets vertex_sets(n_vertices);
  for (const Triangle& t : triangles) {
    for (Index v : t) referenced[v] = true;
    vertex_sets.unite(t[0], t[1]);
    vertex_sets.unite(t[0], t[2]);
  }
  for (Index v = 0; v < n_vertices; ++v) {
    if (!referenced[v]) report.unreferenced_vertices.push_back(v);
  }
  std::vector<long long> component_of_root(n_vertices, -1);
  std::vector<long long> component_of(n_vertices, -1);
  for (Index v = 0; v < n_vertices; ++v) {
    if (!referenced[v]) continue;
    long long& c = component_of_root[vertex_sets.find(v)];
    if (c < 0) {
      c = static_cast<long long>(report.components.size());
      report.components.emplace_back();
    }
    component_of[v] = c;
    ++report.components[c].vertices;
  }
  for (const Triangle& t : triangles) ++report.components[component_of[t[0]]].faces;

  // Edges: group the sorted uses of each undirected edge.
  const std::vector<EdgeUse> uses = edge_uses(triangles, n_vertices);
  DisjointSets corner_sets(3 * triangles.size());  // corners (t, k) joined across shared edges
  DisjointSets boundary_sets(n_vertices);
  std::vector<bool> on_boundary(n_vertices, false);
  // Interior edge adjacency for orientability: (neighbour triangle, same direction?),
  // flat: each of a triangle's three edge uses adds at most one entry to it.
  std::vector<std::pair<std::size_t, bool>> adjacent(3 * triangles.size());
  std::vector<std::uint8_t> adjacent_count(triangles.size(), 0);
  const auto add_adjacent = [&](std::size_t t, std::size_t u, bool same_direction) {
    adjacent[3 * t + adjacent_count[t]++] = {u, same_direction};
  };
  for (std::size_t begin = 0; begin < uses.size();) {
    std::size_t end = begin;
    while (end < uses.size() && uses[end].lo == uses[begin].lo && uses[end].hi == uses[begin].hi) ++end;
    const Index lo = uses[begin].lo, hi = uses[begin].hi;
    const std::size_t count = end - begin;
    ++report.edges;
    ++report.components[component_of[lo]].edges;
    if (count == 1) {
      ++report.boundary_edges;
      boundary_sets.unite(lo, hi);
      on_boundary[lo] = on_boundary[hi] = true;
    } else if (count > 2) {
      report.non_manifold_edges.emplace_back(lo, hi);
      report.components[component_of[lo]].manifold = false;
    } else {
      const EdgeUse& a = uses[begin];
      const EdgeUse& b = uses[begin + 1];
      const bool same_direction = a.forward == b.forward;
      if (same_direction) ++report.inconsistently_oriented_edges;
      add_adjacent(a.triangle, b.triangle, same_direction);
      add_adjacent(b.triangle, a.triangle, same_direction);
    }
    // Triangles sharing an edge are in the same fan of both its endpoints (as in
    // mesh_stats.py, also across a non-manifold edge, which is reported by itself).
    for (std::size_t u = begin + 1; u < end; ++u) {
      for (Index v : {lo, hi}) {
        const std::size_t t0 = uses[begin].triangle, t1 = uses[u].triangle;
        corner_sets.unite(3 * t0 + corner_of(triangles[t0], v), 3 * t1 + corner_of(triangles[t1], v));
      }
    }
    begin = end;
  }

  // Non-manifold vertices: corners of one vertex fall into more than one fan.
  std::vector<std::size_t> fan_of(n_vertices, SIZE_MAX);
  std::vector<bool> is_non_manifold(n_vertices, false);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const Index v = triangles[t][k];
      const std::size_t fan = corner_sets.find(3 * t + k);
      if (fan_of[v] == SIZE_MAX) fan_of[v] = fan;
      else if (fan_of[v] != fan) is_non_manifold[v] = true;
    }
  }
  for (Index v = 0; v < n_vertices; ++v) {
    if (is_non_manifold[v]) {
      report.non_manifold_vertices.push_back(v);
      report.components[component_of[v]].manifold = false;
    }
  }

  // Boundary loops per component.
  std::vector<bool> loop_counted(n_vertices, false);
  for (Index v = 0; v < n_vertices; ++v) {
    if (!on_boundary[v]) continue;
    const std::size_t root = boundary_sets.find(v);
    if (loop_counted[root]) continue;
    loop_counted[root] = true;
    ++report.boundary_loops;
    ++report.components[component_of[v]].boundary_loops;
  }

  // Orientability: propagate a flip bit over interior edges; a contradiction means
  // the component is not orientable (a Moebius strip, a Klein bottle).
  std::vector<signed char> flip(triangles.size(), -1);
  std::vector<std::size_t> stack;
  for (std::size_t seed = 0; seed < triangles.size(); ++seed) {
    if (flip[seed] >= 0) continue;
    flip[seed] = 0;
    stack.push_back(seed);
    while (!stack.empty()) {
      const std::size_t t = stack.back();
      stack.pop_back();
      for (std::size_t i = 3 * t; i < 3 * t + adjacent_count[t]; ++i) {
        const auto [u, same_direction] = adjacent[i];
        const signed char wanted = static_cast<signed char>(flip[t] ^ (same_direction ? 1 : 0));
        if (flip[u] < 0) {
          flip[u] = wanted;
          stack.push_back(u);
        } else if (flip[u] != wanted) {
          report.components[component_of[triangles[t][0]]].orientable = false;
        }
      }
    }
  }

  // Exactly degenerate and duplicate triangles.
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const Triangle& tri = triangles[t];
    if (are_collinear_3(soup.points[tri[0]], soup.points[tri[1]], soup.points[tri[2]])) {
      report.degenerate_faces.push_back(t);
    }
  }
  std::vector<std::pair<Triangle, std::size_t>> sorted;
  sorted.reserve(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    Triangle key = triangles[t];
    std::sort(key.begin(), key.end());
    sorted.emplace_back(key, t);
  }
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 1; i < sorted.size(); ++i) {
    if (sorted[i].first == sorted[i - 1].first) report.duplicate_faces.push_back(sorted[i].second);
  }
  std::sort(report.duplicate_faces.begin(), report.duplicate_faces.end());

  long long referenced_count = 0;
  for (ComponentTopology& c : report.components) {
    c.euler_characteristic = static_cast<long long>(c.vertices) - static_cast<long long>(c.edges) +
                             static_cast<long long>(c.faces);
    referenced_count += static_cast<long long>(c.vertices);
    if (c.manifold && c.orientable) {
      c.genus = (2 - c.euler_characteristic - static_cast<long long>(c.boundary_loops)) / 2;
    }
  }
  report.euler_characteristic = referenced_count - static_cast<long long>(report.edges) +
                                static_cast<long long>(report.faces);
  return report;
}

long long euler_characteristic(const Mesh& mesh) {
  return static_cast<long long>(mesh.number_of_vertices()) - static_cast<long long>(mesh.number_of_edges()) +
         static_cast<long long>(mesh.number_of_faces());
}

std::size_t boundary_loop_count(const Mesh& mesh) {
  std::size_t loops = 0;
  std::vector<bool> seen(mesh.number_of_halfedges(), false);
  for (const Halfedge_index h : mesh.halfedges()) {
    if (!mesh.is_border(h) || seen[h.idx()]) continue;
    ++loops;
    for (Halfedge_index g = h; !seen[g.idx()]; g = mesh.next(g)) seen[g.idx()] = true;
  }
  return loops;
}

long long genus(const Mesh& mesh) {
  return (2 - euler_characteristic(mesh) - static_cast<long long>(boundary_loop_count(mesh))) / 2;
}

}  // namespace ism
