// The polar vertex path (Alexa 2002, section 5.2): the affine map M, d that best sends
// A's shape to B's in least squares (each vertex weighted by its share of the morph
// mesh's area on A and on B, so that dense overlay regions do not dominate) is
// interpolated as A(t) = R^t ((1 - t) I + t S) about the moving centroid, and what it
// leaves over (b - M a - d) is added linearly. A rotated copy of a shape therefore
// turns rigidly instead of collapsing through its centre.
#pragma once

#include <memory>

#include "algorithms/morph/vertex_paths.h"

namespace ism {

std::unique_ptr<VertexPaths> make_polar_paths(const MorphMesh& morph);

}  // namespace ism
