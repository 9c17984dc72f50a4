// MutualTessellation: the common refinement of two triangle meshes A and B embedded
// in one domain (Schreiner et al. 2004, slide 9; Kanai et al. 2000, "Combining two
// embeddings"; Alexa 2002, section 4). It is the map between the two surfaces.
//
// Its nodes are the vertices of A, the vertices of B (a vertex of each at the same
// point is one node) and the crossings of an A-edge with a B-edge in their interiors.
// Every node is known on both meshes exactly: as an element of A (vertex, or a point
// on an edge at rational parameter t) and as an element of B. Its cells are the
// non-empty intersections of an A-face with a B-face, convex polygons listed
// counterclockwise in the domain.
//
// Conventions: an edge point (h, t) is (1 - t) source(h) + t target(h) of halfedge h
// of that mesh; t is an exact rational in (0, 1). Face points are cell interiors and
// are never nodes.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "kernel/kernels.h"

namespace ism {

// Where a node sits on one of the two meshes.
struct MeshPlace {
  enum class Kind : std::uint8_t { vertex, edge, face };
  Kind kind = Kind::vertex;
  std::uint32_t index = 0;  // vertex index, halfedge index or face index
  Exact_rational t;          // edge only: the parameter along the halfedge
  std::array<Exact_rational, 3> weights;  // face only: barycentric weights over face_corners, summing to 1
};

struct TessellationNode {
  MeshPlace on_a, on_b;  // the same point, as an element of A and as an element of B
  Exact_rational u, v;   // its exact position in the common domain
};

struct TessellationCell {
  std::vector<std::uint32_t> nodes;  // counterclockwise in the domain
  std::uint32_t face_a = 0, face_b = 0;
};

struct MutualTessellation {
  std::vector<TessellationNode> nodes;
  // node_of_a_vertex[i] is A-vertex i's node; likewise for B.
  std::vector<std::uint32_t> node_of_a_vertex, node_of_b_vertex;
  // Where each vertex of one mesh lies in the other: a vertex, an edge point or a
  // face point with exact barycentric weights.
  std::vector<MeshPlace> a_vertex_in_b, b_vertex_in_a;
  std::size_t crossings = 0;  // nodes that are proper edge-edge crossings
  std::size_t edges = 0;      // edges of the refinement (overlapping A- and B-pieces counted once)
  std::vector<TessellationCell> cells;
};

}  // namespace ism
