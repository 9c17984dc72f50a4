// MutualTessellation: the common refinement of two triangle meshes A and B embedded
// in one domain (Schreiner et al. 2004, slide 9; Kanai et al. 2000, "Combining two
// embeddings"; Alexa 2002, section 4). It is the map between the two surfaces.
//
// Its nodes are the vertices of A, the vertices of B (a vertex of each at the same
// point is one node) and the crossings of an A-edge with a B-edge in their interiors.
// Every node is known on both meshes: as a vertex, or as a point on an edge. Its cells
// are the non-empty intersections of an A-face with a B-face, convex polygons listed
// counterclockwise in the domain.
//
// Constructed points are implicit (as in Attene's indirect predicates): a node is
// stored by the primitives that define it, and its exact parameters and position are
// evaluated on demand, in exact rationals, from the embeddings' doubles kept here.
// Nothing is ever rounded, and nothing is computed that no one asks for.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "kernel/bounded_real.h"
#include "kernel/kernels.h"
#include "kernel/mesh_element.h"

namespace ism {

// Where a point sits on one of the two meshes: its element, with the element's corner
// vertices from which the tessellation evaluates the point exactly. vertex: corners[0];
// edge: the directed edge corners[0] -> corners[1] (halfedge `index`); face: corners in
// counterclockwise order.
struct MeshPlace : MeshElement {
  std::array<std::uint32_t, 3> corners{};
};

struct TessellationNode {
  MeshPlace on_a, on_b;  // the same point, as an element of A and as an element of B
  bool is_crossing() const { return on_a.kind == MeshPlace::Kind::edge && on_b.kind == MeshPlace::Kind::edge; }
};

// A cell: its nodes are MutualTessellation::cell_nodes[first_node, first_node +
// node_count), counterclockwise in the domain (read them with nodes_of). Kept in one
// flat array for all cells: a vector per cell was an allocation and a free for each of
// an overlay's hundreds of thousands of cells, a tenth of its time.
struct TessellationCell {
  std::uint32_t first_node = 0, node_count = 0;
  std::uint32_t face_a = 0, face_b = 0;
};

// A cell's nodes, as a range over MutualTessellation::cell_nodes.
struct CellNodes {
  const std::uint32_t* first = nullptr;
  const std::uint32_t* last = nullptr;
  const std::uint32_t* begin() const { return first; }
  const std::uint32_t* end() const { return last; }
  std::size_t size() const { return static_cast<std::size_t>(last - first); }
  std::uint32_t operator[](std::size_t k) const { return first[k]; }
};

struct MutualTessellation {
  std::vector<Point_2> uv_a, uv_b;  // the two planar embeddings, per vertex (planar overlays)
  std::vector<Point_3> sphere_a, sphere_b;  // the two sphere embeddings (sphere overlays)
  std::vector<TessellationNode> nodes;
  // node_of_a_vertex[i] is A-vertex i's node; likewise for B.
  std::vector<std::uint32_t> node_of_a_vertex, node_of_b_vertex;
  // Where each vertex of one mesh lies in the other (vertex, edge or face).
  std::vector<MeshPlace> a_vertex_in_b, b_vertex_in_a;
  std::size_t crossings = 0;  // nodes that are proper edge-edge crossings
  std::size_t edges = 0;      // edges of the refinement (overlapping A- and B-pieces counted once)
  std::vector<TessellationCell> cells;
  std::vector<std::uint32_t> cell_nodes;  // every cell's nodes, cell after cell

  CellNodes nodes_of(const TessellationCell& cell) const {
    const std::uint32_t* first = cell_nodes.data() + cell.first_node;
    return {first, first + cell.node_count};
  }
};

// The exact position of a node in the common domain (planar overlays).
std::pair<Exact_rational, Exact_rational> exact_position(const MutualTessellation& m, const TessellationNode& node);

// The exact direction of a node of a sphere overlay (a ray from the centre, not
// normalized): a vertex's own point, or for a crossing the intersection of the two
// arcs' planes on the side where both arcs are.
std::array<Exact_rational, 3> exact_direction(const MutualTessellation& m, const TessellationNode& node);

// For a node on an edge of mesh `side` (0 = A, 1 = B): its exact parameter t along
// that edge, (1 - t) corners[0] + t corners[1]. \pre the node's place there is an edge.
Exact_rational exact_edge_parameter(const MutualTessellation& m, const TessellationNode& node, int side);

// The same for a sphere overlay: the parameter t of the chord point s0 + t (s1 - s0)
// of the edge's sphere images that the node's ray meets (the central projection the
// sphere certificate checks), which is the parameter of the surface point on the
// mesh edge. \pre the node's place on `side` is an edge.
Exact_rational exact_sphere_edge_parameter(const MutualTessellation& m, const TessellationNode& node, int side);

// For a vertex of one mesh inside a face of the other: its exact barycentric weights
// over the face's corners (they sum to one). `place` is from a_vertex_in_b (side 1) or
// b_vertex_in_a (side 0), `point` the vertex's position.
std::array<Exact_rational, 3> exact_face_weights(const MutualTessellation& m, const MeshPlace& place, int side,
                                                const Point_2& point);

// The weights (1 - t, t) of exact_edge_parameter and the weights of exact_face_weights
// in double-double arithmetic with a rigorous error bound (kernel/bounded_real.h), for
// the map builder's filtered path: each weight from determinants of the doubles, 1 - t
// as its own ratio (no cancellation near t = 1). Planar overlays only. Where a bound
// proves nothing the caller evaluates the exact ones.
std::array<BoundedReal, 2> bounded_edge_weights(const MutualTessellation& m, const TessellationNode& node, int side);
std::array<BoundedReal, 3> bounded_face_weights(const MutualTessellation& m, const MeshPlace& place, int side,
                                                const Point_2& point);

// The same for sphere overlays, where a direction r (a ray) lies in a face: the
// weights of the point where r meets the flat triangle of the face's corner rays,
// det[r, s1, s2] : det[s0, r, s2] : det[s0, s1, r], normalized to sum one (the central
// projection the sphere certificate uses).
std::array<Exact_rational, 3> exact_sphere_face_weights(const MutualTessellation& m, const MeshPlace& place, int side,
                                                       const std::array<Exact_rational, 3>& direction);

}  // namespace ism
