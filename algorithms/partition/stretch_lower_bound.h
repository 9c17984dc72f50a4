// A lower bound on the symmetric stretch of every map that respects a partition.
//
// A map that sends each patch onto its partner has, with both surfaces at unit area and
// a_p, b_p the patch's areas on A and B, E_ab = sum_T area_B(T) (G^2 + g^2) / 2 >=
// sum_T area_B(T) G g = sum_T b_T^2 / a_T >= sum_p b_p^2 / a_p (AM-GM, then Cauchy-
// Schwarz over the patch's triangles), and likewise E_ba >= sum_p a_p^2 / b_p. So
//     sqrt((sum_p b_p^2 / a_p + sum_p a_p^2 / b_p) / 2)
// bounds the symmetric stretch of algorithms/map/stretch.h from below; it is 1 exactly
// when every patch has the same share of its surface on both meshes. ISM's pipeline
// uses it to choose between partitions traced in two orders: the optimizer can lower
// the stretch towards the bound but never below it.
#pragma once

#include "kernel/mesh_partition.h"

namespace ism {

// \pre the partition is complete (every refined face in a patch, face_patch >= 0).
// +infinity when a patch has no area on one mesh.
double partition_stretch_lower_bound(const MeshPartition& partition);

}  // namespace ism
