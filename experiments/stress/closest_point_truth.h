// Ground truth of a copy whose connectivity differs from the original's (remeshed,
// decimated): each vertex's true partner is its closest point on the other mesh
// (CGAL AABB tree). For a copy that keeps the connectivity (noised, rigidly moved)
// vertex i's partner is vertex i.
#pragma once

#include "experiments/stress/ground_truth.h"
#include "kernel/mesh.h"

namespace ism::experiments {

GroundTruth closest_point_truth(const Mesh& a, const Mesh& b);

// \pre a and b have the same number of vertices.
GroundTruth same_vertex_truth(const Mesh& a, const Mesh& b);

}  // namespace ism::experiments
