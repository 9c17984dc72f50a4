// Topological and validity facts of a TriangleSoup, computed without assuming that
// the soup is a manifold, so that `ism info` can say exactly why a mesh is unusable.
//
// Definitions (they match ../shared/data/meshes/mesh_stats.py, whose numbers the
// manifest lists):
//  - edges are unordered vertex pairs used by at least one triangle;
//  - euler_characteristic = referenced vertices - edges + triangles;
//  - components are connected through shared vertices; unreferenced vertices are in none;
//  - boundary edges have one incident triangle, boundary loops are the connected
//    components of the boundary-edge graph;
//  - a non-manifold edge has more than two triangles; a non-manifold vertex is one
//    whose incident triangles do not form one fan (connected through shared edges);
//  - genus of a component is (2 - chi - b) / 2, defined only for manifold,
//    orientable components;
//  - a degenerate triangle has three exactly collinear corners (exact predicate);
//  - duplicate triangles use the same three vertices (in any order).
#pragma once

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "kernel/mesh.h"
#include "kernel/triangle_soup.h"

namespace ism {

struct ComponentTopology {
  std::size_t vertices = 0;  // referenced vertices
  std::size_t edges = 0;
  std::size_t faces = 0;
  std::size_t boundary_loops = 0;
  long long euler_characteristic = 0;
  bool manifold = true;
  bool orientable = true;
  std::optional<long long> genus;  // set when manifold and orientable
};

struct TopologyReport {
  std::size_t vertices = 0;  // all vertices of the file
  std::size_t faces = 0;     // triangles after triangulating polygons
  std::size_t edges = 0;
  std::size_t boundary_edges = 0;
  std::size_t boundary_loops = 0;
  long long euler_characteristic = 0;
  std::vector<ComponentTopology> components;  // ordered by their smallest vertex index

  std::vector<std::pair<Index, Index>> non_manifold_edges;  // (smaller, larger) vertex index
  std::vector<Index> non_manifold_vertices;
  std::vector<Index> unreferenced_vertices;
  std::vector<std::size_t> degenerate_faces;  // triangle indices
  std::vector<std::size_t> duplicate_faces;   // every later copy of an earlier triangle
  std::size_t inconsistently_oriented_edges = 0;  // interior edges used twice in one direction

  bool manifold() const { return non_manifold_edges.empty() && non_manifold_vertices.empty(); }
  bool orientable() const;
  // Orientable and already oriented consistently (no edge needs a flip).
  bool consistently_oriented() const { return orientable() && inconsistently_oriented_edges == 0; }
  // Sum of the components' genera; empty when one of them has none.
  std::optional<long long> genus() const;
  // One sentence per reason the mesh cannot be mapped (empty when it can).
  std::vector<std::string> mapping_problems() const;
};

TopologyReport analyze_topology(const TriangleSoup& soup);

// The same definitions on a halfedge mesh (every vertex, edge and face of it): the one
// place the project computes them.
long long euler_characteristic(const Mesh& mesh);
std::size_t boundary_loop_count(const Mesh& mesh);
// (2 - chi - boundary loops) / 2; meaningful for a connected mesh.
long long genus(const Mesh& mesh);

}  // namespace ism
