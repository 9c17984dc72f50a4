// Feature alignment of a map (Schreiner et al. 2004, slide 13: the symmetric stretch
// aligns features by itself, so few need to be given). A pair's landmark list is split:
// K landmarks are given to the map, chosen in farthest-point order on A (Euclidean,
// from the first landmark: each next one is the landmark farthest from those chosen,
// ties to the lower row); the others are held out. For each held-out landmark the map's
// image of its vertex is compared with its partner, in both directions, as a percentage
// of the target mesh's bounding-box diagonal.
//
// The baseline sends each held-out landmark to the closest point of the other mesh
// after centring both meshes (bounding-box centres) and scaling them to the same
// bounding-box diagonal: what a map must beat to be worth its features.
#pragma once

#include <cstddef>

#include "algorithms/partition/feature_input.h"
#include "kernel/inter_surface_map.h"
#include "kernel/mesh.h"

namespace ism::experiments {

struct GivenAndHeldOut {
  FeaturePairs given, held_out;
};

GivenAndHeldOut split_landmarks(const FeaturePairs& all, const Mesh& a, std::size_t given);

struct LandmarkError {
  double mean_ab = 0, max_ab = 0, mean_ba = 0, max_ba = 0;  // % of the target's bbox diagonal
};

// Through the map. \pre every held-out landmark is a vertex of its mesh.
LandmarkError map_landmark_error(const InterSurfaceMap& map, const FeaturePairs& held_out);

// Closest point after centring and scaling (the baseline).
LandmarkError nearest_point_error(const Mesh& a, const Mesh& b, const FeaturePairs& held_out);

}  // namespace ism::experiments
