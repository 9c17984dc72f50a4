// Consistent partitioning of two meshes from corresponding features (Schreiner et al.,
// Inter-Surface Mapping 2004, slides 10-14 / Sec. 3, after Praun et al. 2001).
//
// Candidate paths between all feature pairs are traced on A (Steiner-graph Dijkstra,
// network edges and vertices blocked) and tried in increasing length. A candidate is
// accepted only on both meshes at once:
//  (1) no crossing: traced with the network blocked; a stored trace cut by a newer path
//      is re-traced (counters.retraced_crossing);
//  (2) same sector: B's path is traced inside the sectors (gaps between consecutive
//      path ends) that A's path uses at both endpoints;
//  (3) spanning tree first (union-find), then only paths that split no network face
//      (checked on both meshes) until every network face is a disk, then separating
//      paths until every face is a triangle (3 sides, none with fewer);
//  (4) with `simplicial_network`, no second interior path between two features already
//      joined, so the interior network has no double edge (ISM's base mesh: Schreiner
//      et al. simplify both meshes to it by edge collapses, and the link condition
//      forbids the collapse that would make two edges join the same two vertices).
//      Boundary-loop pieces are committed before any candidate and are exempt.
// Boundary loops are paths from the start (a loop without a feature gets one; loops
// without features are matched by decreasing vertex count). When the queue runs dry
// before every face is a triangle, a feature is inserted on both meshes at the centre
// of the first unfinished network face (the refined face farthest from its boundary,
// found on each mesh inside the corresponding face) and tracing resumes.
//
// Preconditions: A and B are connected, closed or bounded, oriented manifolds of the
// same genus and boundary count; features are distinct vertex ids on each mesh.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "algorithms/geodesic/steiner_graph.h"
#include "kernel/mesh.h"
#include "kernel/mesh_partition.h"

namespace ism {

struct PartitionOptions {
  SteinerGraphOptions steiner;  // mean_edge_length is taken per original mesh
  bool validate_every_step = false;
  // The certificate (validation/partition_certificate.h cannot be linked here): returns
  // an empty string when the partition is legal, the failure otherwise. `validate` is
  // the full certificate, called at the end (when set); `validate_step` is called after
  // every accepted path when validate_every_step is set, on a network under
  // construction whose faces are not disks yet (so it should check only the
  // refinement, the paths and the cyclic orders: certify_partition(p, a, b, false)).
  std::function<std::string(const MeshPartition&)> validate;
  std::function<std::string(const MeshPartition&)> validate_step;
  std::function<void(const std::string&)> progress;  // one line per event, may be empty
  std::size_t max_inserted_features = 64;
  // When set, a further cap read at every insertion, which another thread may lower
  // while this partition runs (the map pipeline traces two path orders at once, and
  // the second's cap is known when the first ends).
  const std::atomic<std::size_t>* inserted_limit = nullptr;
  bool simplicial_network = false;  // rule (4): at most one path per pair of features
  // Candidates in increasing order of the longer of their lengths on A and on B, each
  // over the root of its surface's area, instead of A's length alone (Schreiner et al.
  // trace "in order of increasing length" on both meshes; a path must be short on both
  // to come first). B's length is known only once a candidate is traced there, so a
  // popped candidate gets its B path and goes back into the queue when that is longer
  // than the next candidate's key (counted: deferred_by_b). Against paths that are
  // short on A but forced around a handle on B, a Dehn twist that the legality
  // conditions cannot see (docs/stress.md); the longer rather than the mean, so that
  // a path that is merely shorter on B does not jump the queue.
  bool order_by_longer_length = false;
  // Kanai mode (Kanai et al. 2000, "Partition control mesh"): when not empty, the faces
  // of the control mesh over feature ids (counterclockwise, polygons allowed). Only its
  // edges are traced (shortest first, same legality machinery, B follows A's sectors),
  // no feature is inserted, and the tiles found by mesh grouping (network faces) must
  // be the control mesh's faces with the same corner cycles, else the result is not
  // legal. The control mesh's rotation is checked after tracing, not imposed on A.
  std::vector<std::vector<std::uint32_t>> control_faces;
};

// Feature pairs (vertex of A, vertex of B); feature id = position in the list.
MeshPartition partition_consistently(const Mesh& a, const Mesh& b,
                                     const std::vector<std::pair<std::uint32_t, std::uint32_t>>& features,
                                     const PartitionOptions& options = {});

}  // namespace ism
