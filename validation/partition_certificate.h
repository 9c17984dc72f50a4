// Exact certificate of a consistent partition (ISM 2004, "legality conditions";
// Kanai 2000, tiles). Uses only kernel/ code and the MeshPartition value, never the
// tracer that built it. Checks, on both meshes:
//  - "refinement": every refined face is positively oriented in the barycentric
//    coordinates of its original face, so the refined mesh is a real subdivision of
//    the original. The coordinates are evaluated here, exactly, as the map's places
//    are (an edge point at t is (1 - t, t) in rationals; a face point's weights
//    normalized exactly): the certificate shares no evaluation with the refiner;
//  - "path_endpoints": every path starts and ends at its features' refined vertices;
//  - "paths_simple": consecutive path vertices are joined by a refined edge, no vertex
//    or edge repeats inside a path;
//  - "paths_disjoint": paths share no edge and no vertex except features at their ends,
//    and no path passes through a feature;
//  - "cyclic_order": the path ends around every feature come in the same cyclic order
//    on A and B (combinatorial, from the halfedge rotation);
//  - "patch_disk": every patch is one connected set of faces whose open interior has
//    Euler characteristic 1 (a disk) and every face belongs to a patch;
//  - "patch_sides": walking each patch's boundary with the patch on its left gives
//    exactly its listed sides in order, on A and on B (isomorphic patch graphs with the
//    same orientation), and every side of every path bounds exactly one patch.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>

#include "kernel/mesh.h"
#include "kernel/mesh_partition.h"
#include "kernel/predicates.h"
#include "kernel/surface_point.h"

namespace ism {

struct PartitionCertificate {
  bool legal = false;
  std::size_t faces_checked = 0, negative_faces = 0, paths_checked = 0, features_checked = 0, patches_checked = 0;
  std::string failed_check;  // empty when legal; else one of the names above
  int failure_side = -1;     // 0 = A, 1 = B
  long long failure_index = -1;  // the face, path, feature or patch concerned
  std::string failure;       // a sentence
};

// \pre original_a / original_b are the meshes the partition was computed from.
// With check_patches = false only the refinement, the paths and the cyclic orders are
// checked (a network under construction, whose faces are not disks yet).
PartitionCertificate certify_partition(const MeshPartition& partition, const Mesh& original_a, const Mesh& original_b,
                                       bool check_patches = true);

// The "refinement" test of one refined face: the sign of det[p, q, r] of its corners'
// exact barycentric coordinates in original face f (positive: a real piece of f);
// nothing when a corner does not lie on the closed face f.
std::optional<Orientation> refined_face_orientation(const std::array<SurfacePoint, 3>& corners, Face_index f,
                                                    const Mesh& original);

}  // namespace ism
