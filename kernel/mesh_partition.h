// MeshPartition: two meshes cut into the same patches along corresponding paths
// (ISM, Schreiner et al. 2004, "Consistent mesh partitioning"; Kanai et al. 2000,
// "Partitioning meshes"). A plain value type: produced by
// algorithms/partition/consistent_partition.h, checked by
// validation/partition_certificate.h, consumed by the per-tile maps.
//
// Each side (0 = mesh A, 1 = mesh B) is the input mesh refined so that every path runs
// along refined edges; every refined vertex remembers its place on the ORIGINAL mesh
// and every refined face the original face that contains it. Feature f is refined
// vertex feature_vertex[f] on each side; path p runs from feature paths[p].from to
// paths[p].to through side.path_vertices[p] (both endpoints included). A patch is a
// topological disk whose boundary, walked with the patch on the left, is the cyclic
// list `sides` — the same list on A and on B. A patch may touch one feature twice
// (a repeated corner); sides then repeat corners but never a (path, direction) pair.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "kernel/mesh.h"
#include "kernel/surface_point.h"

namespace ism {

struct PartitionSide {
  Mesh refined;
  std::vector<SurfacePoint> vertex_on_original;  // by refined vertex index
  std::vector<std::uint32_t> face_original;      // by refined face index
  std::vector<int> face_patch;                   // by refined face index
  std::vector<std::uint32_t> feature_vertex;     // by feature id
  std::vector<std::vector<std::uint32_t>> path_vertices;  // by path id, from -> to
};

struct PartitionPath {
  std::uint32_t from = 0, to = 0;  // feature ids
  bool on_boundary = false;        // a piece of a boundary loop of the meshes
};

struct PatchSide {
  std::uint32_t path = 0;
  bool reversed = false;  // walked from `to` to `from`
};

struct PartitionPatch {
  std::vector<PatchSide> sides;        // counterclockwise (patch on the left)
  std::vector<std::uint32_t> corners;  // corners[k] = feature where sides[k] starts
};

// Why candidate paths were turned down while tracing (ISM's legality conditions).
struct PartitionCounters {
  std::size_t candidates = 0;           // traced on A, first traces and re-traces
  std::size_t accepted = 0;
  std::size_t retraced_crossing = 0;    // stale: a newer path cuts its faces, re-traced avoiding it
  std::size_t sector_mismatch = 0;      // B's free shortest path left/entered another sector; re-traced inside it
  std::size_t rejected_no_path_b = 0;   // no path on B inside the required sectors
  std::size_t rejected_cycle_before_tree = 0;
  std::size_t rejected_separating = 0;  // would split a network face before all faces are disks
  std::size_t rejected_face_shape = 0;  // would create a patch with fewer than 3 sides
  std::size_t rejected_self_crossing = 0;
  std::size_t rejected_double_path = 0;  // simplicial_network: the two features are already joined
  std::size_t deferred_by_b = 0;         // order_by_longer_length: back into the queue once B's length was known
  std::size_t validations = 0;          // certificate runs during tracing
};

struct MeshPartition {
  PartitionSide side[2];
  std::size_t features = 0;           // user features + inserted ones (ids >= user count)
  std::vector<PartitionPath> paths;
  std::vector<PartitionPatch> patches;
  std::size_t inserted_features = 0;
  // Only a certificate sets `legal` (partition_consistently with a validator; see
  // algorithms/pipeline/certified_partition.h): a partition traced without one stays
  // `uncertified`, and map builders refuse it like an illegal one.
  enum class Verdict { uncertified, legal, illegal };
  Verdict verdict = Verdict::uncertified;
  std::string failure;  // why not, when illegal
  PartitionCounters counters;
  bool legal() const { return verdict == Verdict::legal; }
};

inline std::string to_string(MeshPartition::Verdict verdict) {
  switch (verdict) {
    case MeshPartition::Verdict::legal: return "legal";
    case MeshPartition::Verdict::illegal: return "illegal";
    case MeshPartition::Verdict::uncertified: break;
  }
  return "uncertified";
}

}  // namespace ism
