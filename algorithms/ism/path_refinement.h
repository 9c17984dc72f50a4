// Carrying a partition's paths through the vertex splits of a progressive mesh: the
// first piece of crossing paths at coarse levels (docs/ism.md, "Next: crossing paths
// at coarse levels"). Once a path has moved at a coarse level, the refined chains of
// the original partition no longer describe it, and each split must say where the path
// runs on the finer level. This is that rule, decided from connectivity alone.
//
// A split of s into s and u hands each edge of s to s or to u (a wing vertex, the
// third corner of a recreated face, keeps both) and adds edge (s, u). A path p -> s ->
// q becomes p -> s -> q, p -> u -> q or p -> s -> u -> q (p -> u -> s -> q), the route
// whose edges exist on the finer level; where a wing leaves two routes, the one the
// original partition had is taken (u on this path in its chain's order, or not), so
// unmoved paths come back exactly as the partition traced them, loops at a feature
// included. Where a move put s or a neighbour of it on the path, one-vertex routes come
// first (the original has no place for u there, and a route through both could run
// the path around a face). The recreated faces take the patch of a
// neighbour across an edge on no path, and the split is refused when the patches
// around s and u are then not separated by paths exactly (two paths would share edge
// (s, u), or a path would run between two faces of one patch).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "algorithms/ism/progressive_mesh.h"

namespace ism {

// One level's partition: its paths as vertex chains and every live face's patch.
struct LevelPartition {
  std::vector<std::vector<std::uint32_t>> paths;  // by path: feature, inner vertices, feature
  std::vector<int> face_patch;                    // by face id; meaningful on live faces
  std::vector<int> vertex_path;                   // by vertex: the path it is inside, or -1 (features: -1)
};

// How the original partition ran, for the choice a wing leaves open.
struct OriginalPaths {
  std::vector<int> vertex_path;                // by vertex: the path it is inside, or -1
  std::vector<std::uint32_t> chain_index;      // by vertex inside a path: its index in the chain
  std::vector<std::size_t> chain_size;         // by path: its chain's length
};

OriginalPaths original_paths(const std::vector<std::vector<std::uint32_t>>& chains, std::size_t vertices);

// The base level of a simplification: each path from its first to its last vertex,
// the faces' patches as the simplification recorded them.
LevelPartition base_level_partition(const std::vector<std::vector<std::uint32_t>>& chains,
                                    const std::vector<int>& face_patch, std::size_t vertices);

// The two elementary moves of an edge path across one face (docs/ism.md), which
// generate every deformation of a path across a disk; each keeps the partition legal
// (paths simple and disjoint but at features, patches disks) or returns false and
// changes nothing. `vertex_feature`: by vertex, its feature id or -1.
//  push: path k's edge (chain[i], chain[i + 1]) = (a, b) moves over the face (a, b, w)
//        beside it, w inside that face's patch and no feature: the path runs a -> w -> b
//        and the face joins the patch on the edge's other side. `left`: the face on the
//        left of a -> b (else the one on its right).
//  lift: the inverse. Path k's chain[i - 1], chain[i], chain[i + 1] = a, v, b, with v no
//        feature and the only face at v on one side of the path (a, v, b) (edge (a, b)
//        on no path): the path runs a -> b, the face joins the patch across (a, b), and
//        v is inside that patch.
bool push_path(const MeshLevel& level, const std::vector<int>& vertex_feature, std::size_t k, std::size_t i, bool left,
               LevelPartition& partition);
bool lift_path(const MeshLevel& level, std::size_t k, std::size_t i, LevelPartition& partition);

// What a move would change, when it is legal (the same tests; nothing changes).
struct PushSite {
  std::uint32_t face = 0, vertex = 0;  // the face pushed over and its corner w
  int joins = -1;                      // the patch the face joins
};
struct LiftSite {
  std::uint32_t face = 0;  // the face (a, v, b)
  int joins = -1;          // the patch it joins
};
std::optional<PushSite> push_site(const MeshLevel& level, const std::vector<int>& vertex_feature, std::size_t k,
                                  std::size_t i, bool left, const LevelPartition& partition);
std::optional<LiftSite> lift_site(const MeshLevel& level, std::size_t k, std::size_t i, const LevelPartition& partition);

// Carries `partition` from the level before `split` to `finer`, the level after it.
// Each place of s in a chain takes the first route, in the original's preference, that
// joins its neighbours; false when the routes so chosen leave the partition illegal
// (the other routes are not searched), `partition` then unspecified.
// \pre `split` was just applied to `finer`.
bool carry_through_split(const MeshLevel& finer, const VertexSplit& split, const OriginalPaths& original,
                         LevelPartition& partition);

}  // namespace ism
