// The stress suite's automatic features (docs/stress.md): a user with a high-genus
// model rarely has landmarks, so they are chosen by a rule.
//
// On A: 2 g + 4 vertices (g the genus) in farthest-point order of edge-graph distance
// (Dijkstra over edge lengths): the first is the vertex farthest from vertex 0, each
// next one the vertex farthest from those chosen; ties go to the lower index, a vertex
// of a component not reached yet counts as farthest, and vertices on no edge are never
// chosen (nor counted as vertex 0). More
// features for more handles, because the consistent partition needs at least one
// path around each handle; it inserts more itself where these do not suffice.
//
// On B: a feature's partner is the vertex of B closest to its true partner point
// (the ground truth), skipping vertices already taken.
#pragma once

#include <cstddef>

#include "algorithms/partition/feature_input.h"
#include "experiments/stress/ground_truth.h"
#include "kernel/mesh.h"

namespace ism::experiments {

// \throw PreconditionError when a has fewer than `count` vertices on edges.
std::vector<std::uint32_t> farthest_point_vertices(const Mesh& a, std::size_t count);

// 2 g + 4.
std::size_t stress_feature_count(long long genus);

// The features on A paired with their partners on B. \pre b has at least as many
// vertices as there are features.
FeaturePairs stress_features(const Mesh& a, const Mesh& b, const GroundTruth& truth);

}  // namespace ism::experiments
