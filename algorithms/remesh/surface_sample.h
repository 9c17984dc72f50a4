// A point of a mesh named by where it lies: a face and barycentric weights over the
// face's corners in face_corners order. Remeshing and geometry images sample a mesh
// through a parameterization; the sample's position is only rounded output, never fed
// to a predicate.
#pragma once

#include <array>

#include "kernel/mesh.h"

namespace ism {

struct SurfaceSample {
  Face_index face;
  std::array<double, 3> weights{1.0, 0.0, 0.0};  // non-negative, summing to one
};

// The sample's point on `mesh`: the weighted combination of its face's corners.
Point_3 sample_position(const Mesh& mesh, const SurfaceSample& sample);

}  // namespace ism
