// MapBuilder: turns an exact mutual tessellation into an InterSurfaceMap
// (kernel/inter_surface_map.h), the one place where the overlay's exact rationals are
// rounded to the doubles a map file stores.
//
// Callers give each node's exact place on the original meshes as weights over the
// corners of one face (ExactSurfacePoint::InFace; zeros allowed) and each cell as a counterclockwise
// node list. The builder
//  - makes places canonical: a zero weight moves the node to the edge or vertex it
//    lies on, so a point on an edge is one node shared by the faces on both sides;
//  - rounds each weight once, to nearest; the rounded doubles then define the map;
//  - chooses each cell's first node so that its fan is strictly counterclockwise in
//    both faces after rounding (decided by exact predicates on the rounded weights);
//    a cell without such a corner (straight angles, or a sliver that rounding bent) is
//    split into triangles around a new node at its exact centroid.
// Whether the result is bijective is decided afterwards by the certificate, never
// here: a cell that no choice repairs is emitted as it is and the map will fail to
// certify.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "kernel/bounded_real.h"
#include "kernel/inter_surface_map.h"
#include "kernel/key_index_map.h"
#include "kernel/kernels.h"
#include "kernel/surface_point.h"

namespace ism {

// Exact points are ExactSurfacePoint::InFace (kernel/surface_point.h): weights over the
// corners of `face` in the triangle list's order, here non-negative and summing to one.

// Whether every vertex carrying weight in `p` is a corner of face `face`.
bool lies_on_face(const ExactSurfacePoint::InFace& p, std::uint32_t face, const std::vector<Triangle>& triangles);

// sum += term, assigned when sum is zero: every rational operation normalizes by a gcd,
// and the sums of exact places mostly start from zero.
void add_exact(Exact_rational& sum, const Exact_rational& term);

// out += scale * p, p's weights moved to the slots of the same vertices in out's face
// (how a place of one face is written in the frame of another face holding it).
// \throw PreconditionError when p does not lie on out's face.
void add_scaled(ExactSurfacePoint::InFace& out, const ExactSurfacePoint::InFace& p, const Exact_rational& scale,
                const std::vector<Triangle>& triangles);

// The canonical rounded place of weights over the corners of `face` given with error
// bounds (kernel/bounded_real.h), when the bounds prove which weights are zero (only
// exact zeros count), that the others are positive and how each rounds; nothing
// otherwise. Equal, when given, to what MapBuilder::add_node makes of the exact
// weights.
std::optional<MapPlace> rounded_canonical_place(std::uint32_t face, const std::array<BoundedReal, 3>& weights,
                                                const std::vector<Triangle>& triangles);

class MapBuilder {
 public:
  // The meshes the places refer to (embedded in the map, hashed).
  MapBuilder(const std::vector<Point_3>& points_a, const std::vector<Triangle>& triangles_a,
             const std::vector<Point_3>& points_b, const std::vector<Triangle>& triangles_b);

  // Adds a node and returns its index; a node whose canonical places equal an earlier
  // node's is that node. \pre weights non-negative, summing to one.
  std::uint32_t add_node(const ExactSurfacePoint::InFace& on_a, const ExactSurfacePoint::InFace& on_b);
  // The same for a node whose places are already canonical and rounded, e.g. by
  // rounded_canonical_place below (the same doubles as the exact entry would give).
  std::uint32_t add_node(const MapNode& node);

  // Room for this many nodes, cells and cell corners without growing.
  void reserve(std::size_t nodes, std::size_t cells, std::size_t corners);

  // Nodes given to each entry (nodes_filtered: given rounded).
  std::size_t nodes_filtered() const { return nodes_filtered_; }
  std::size_t nodes_exact() const { return nodes_exact_; }

  // Adds a cell lying in face_a of A and face_b of B, nodes counterclockwise; `tag`
  // (e.g. the cell's patch) follows the cell, and its pieces, into cell_tags().
  void add_cell(std::uint32_t face_a, std::uint32_t face_b, const std::vector<std::uint32_t>& nodes_ccw,
                std::uint32_t tag = 0);

  // The map; cells whose fans are fixed up as described above. The builder is spent.
  InterSurfaceMap finish(std::string options_json);

  std::size_t centroid_splits() const { return centroid_splits_; }
  // After finish(): the tag of every cell of the map, in cell order.
  const std::vector<std::uint32_t>& cell_tags() const { return cell_tags_; }
  const std::vector<Triangle>& triangles_a() const { return map_.mesh_a.triangles; }
  const std::vector<Triangle>& triangles_b() const { return map_.mesh_b.triangles; }

 private:
  // A cell added but not yet rotated into place: its nodes are
  // pending_nodes_[begin, end) (one array for all, not a vector per cell).
  struct PendingCell {
    std::uint32_t face_a, face_b, tag;
    std::size_t begin, end;
  };
  MapPlace canonical(const ExactSurfacePoint::InFace& place, const std::vector<Triangle>& triangles) const;
  std::uint32_t insert(const MapNode& node);  // checked, deduplicated
  bool fan_is_positive(const PendingCell& cell, std::size_t first) const;

  InterSurfaceMap map_;
  std::vector<PendingCell> cells_;
  std::vector<std::uint32_t> pending_nodes_;
  // Equal nodes are found by a hash of their fields (a std::unordered_map keyed by the
  // fields' bytes allocated a string per node): the first node with each hash, then
  // per node the next one with the same hash (none: -1), compared field by field.
  KeyIndexMap node_by_hash_;
  std::vector<std::uint32_t> next_same_hash_;
  std::vector<std::uint32_t> cell_tags_;
  std::size_t centroid_splits_ = 0;
  std::size_t nodes_filtered_ = 0, nodes_exact_ = 0;
};

}  // namespace ism
