// How far a map is from the ground truth of a stress pair (docs/stress.md): for every
// vertex of A, the distance from its image on B to its true partner, as a percentage
// of B's bounding-box diagonal; likewise for every vertex of B on A.
#pragma once

#include "experiments/stress/ground_truth.h"
#include "kernel/inter_surface_map.h"

namespace ism::experiments {

struct TruthError {
  double mean_ab = 0, max_ab = 0, mean_ba = 0, max_ba = 0;  // % of the target's bbox diagonal
};

// \pre the truth has one point per vertex of each of the map's meshes.
TruthError map_truth_error(const InterSurfaceMap& map, const GroundTruth& truth);

}  // namespace ism::experiments
