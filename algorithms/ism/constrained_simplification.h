// Constrained simplification of a consistently partitioned mesh to its base mesh
// (Schreiner et al. 2004, slide 10: "progressive mesh representations of both meshes,
// resulting in two base meshes with identical connectivities. The edge collapse
// sequence must preserve the topology of the paths").
//
// Input is one side of a MeshPartition (its refined mesh, where every path runs along
// edges). Halfedge collapses u -> v (v keeps its position, so refinement restores
// every position bit for bit) in quadric-error order (Garland and Heckbert 1997,
// cost of the kept position under the summed quadrics), under these rules:
//  - a feature vertex is never removed;
//  - a vertex inside a path collapses only into its neighbour along that path (so the
//    path stays a chain of edges between the same features, and the removed vertex's
//    place is on the path's new edge);
//  - a vertex inside a patch collapses into any neighbour;
//  - the link condition holds (Dey et al. 1999; Hoppe 1996), so the surface and every
//    patch keep their topology;
//  - no face flips: the normal of every changed face before and after has a positive
//    dot product, decided exactly (kernel/predicates.h normal_agreement_3).
// When no collapse passes these tests while non-feature vertices remain, a relaxed
// phase drops the last rule (flips and flat coarse faces are counted; the map built on these levels is
// certified in its own right, so a flipped coarse face costs quality, never validity).
// Both meshes end, when the partition is simplicial, as their base mesh: vertices =
// features, edges = paths, one face per patch.
//
// Each removed vertex records its place on the coarser level: on the new path edge
// by arc-length fraction, or for a patch vertex in the new face that holds it in the
// polar chart of its one-ring (angles scaled to 2 pi, radii = edge lengths; Eck et
// al. 1995 / Lee et al. 1998 use the same chart to parameterize a removed vertex).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/ism/progressive_mesh.h"
#include "kernel/mesh_partition.h"

namespace ism {

struct SimplificationOptions {
  bool relax_when_stuck = true;  // allow normal flips once the strict rules stall
  std::function<void(const std::string&)> progress;  // one line per event, may be empty
};

struct ConstrainedSimplification {
  ProgressiveMesh pm;               // over the side's refined mesh (ids = refined ids)
  std::vector<int> vertex_feature;  // by vertex: feature id, -1 otherwise
  std::vector<int> face_patch;      // by face: patch id
  std::size_t strict_collapses = 0, relaxed_collapses = 0;
  std::size_t remaining_vertices = 0;  // non-feature vertices left in the coarsest level
  bool reached_base = false;           // only features left and one face per patch
  // Why candidate collapses were turned down (every try, both phases).
  struct Rejections {
    std::size_t not_an_edge = 0, link_condition = 0, boundary_pinch = 0, normal_flip = 0;
  } rejected;
};

// \pre side is 0 (A) or 1 (B) of a partition whose patches are disks bounded by paths.
ConstrainedSimplification simplify_to_base(const MeshPartition& partition, int side,
                                           const SimplificationOptions& options = {});

// The base mesh by patch: corners as feature ids in the face's orientation, rotated to
// start at the smallest. Empty when the simplification did not reach the base mesh.
std::optional<std::vector<FaceCorners>> base_faces_by_patch(const ConstrainedSimplification& s,
                                                            std::size_t patches);

}  // namespace ism
