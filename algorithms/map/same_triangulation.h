// Whether two regions of triangle meshes are the same triangulation: one bijection of
// their faces and vertices that keeps every face's corner order and every adjacency,
// grown from one seed halfedge of each region. Purely combinatorial (no coordinate is
// read), so a mesh and any copy of it with the same connectivity are recognized
// however the copy's coordinates were moved or rounded.
//
// Why the tile maps need it: Alexa (2002, section 3) notes that meshes which already
// share connectivity need no correspondence search, the correspondence is given.
// Kanai's tiles embed both meshes of a patch independently, and for such a pair the
// two embeddings agree only up to rounding, which the exact overlay turns into cells
// too thin to survive rounding (docs/stress.md). algorithms/map/tile_map.cpp uses this
// test to draw B's tile with A's embedding when the two tiles are the same.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "kernel/mesh.h"

namespace ism {

// `continues(h)`: whether the region goes on across halfedge h of one of its faces,
// into the face of opposite(h). The region is what the seed's face reaches that way.
using RegionContinues = std::function<bool(Halfedge_index)>;

struct RegionMatch {
  std::vector<long> vertex_b;  // per vertex of mesh a: its vertex of b, -1 outside the region
  std::size_t faces = 0;       // faces matched (the region's size on either mesh)
};

// The bijection that sends seed_a to seed_b (face(seed_a) to face(seed_b), source to
// source, target to target), when it exists: each region continues across a halfedge
// exactly where the other does, and the vertices matched are one to one. Nothing when
// it does not. \pre both seeds have a face; `continues(h)` only where opposite(h) has
// one; neither mesh has removed elements (indices are dense, as in build_mesh's).
std::optional<RegionMatch> match_regions(const Mesh& a, Halfedge_index seed_a, const RegionContinues& continues_a,
                                         const Mesh& b, Halfedge_index seed_b, const RegionContinues& continues_b);

}  // namespace ism
