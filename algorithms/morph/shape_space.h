// Shape spaces of many meshes (Alexa 2002, section 6; Schreiner et al. 2004, slide 24):
// maps from one reference mesh R to k others give every shape on R's connectivity
// (each vertex of R placed at its image on the other mesh: the common connectivity),
// and then shapes can be blended linearly and analysed by PCA.
//
// A shape is 3V doubles, x y z per vertex of R in R's vertex order.
#pragma once

#include <vector>

#include "kernel/inter_surface_map.h"

namespace ism {

using Shape = std::vector<double>;

// R's own shape (mesh A of the map).
Shape reference_shape(const InterSurfaceMap& map);

// B's shape on R's connectivity: each vertex of A at its image on B (the linear
// interpolation of B's coordinates over the element of B holding it).
Shape resampled_shape(const InterSurfaceMap& map);

// sum_i weights[i] shapes[i]. \throw PreconditionError when the counts or sizes differ.
Shape blend_shapes(const std::vector<Shape>& shapes, const std::vector<double>& weights);

// Principal component analysis of k shapes: the mean, and the modes (unit vectors in
// R^{3V}, orthonormal) in order of decreasing variance, with the sample variance
// (divided by k - 1) of the shapes along each. Modes whose variance is below 1e-12 of
// the largest, or at roundoff level (1e-20 of the shapes' summed squared size), are
// left out; at most k - 1 remain. A mode's sign is fixed so that its
// component of largest magnitude (the first such) is positive, which makes the result
// deterministic. Computed from the k x k Gram matrix (Eigen's SelfAdjointEigenSolver),
// so the cost is O(k^2 V), not O(V^2).
struct ShapeSpace {
  Shape mean;
  std::vector<Shape> modes;
  std::vector<double> variances;
};

// \throw PreconditionError for no shapes or shapes of different sizes.
ShapeSpace principal_shapes(const std::vector<Shape>& shapes);

// mean + c sqrt(variance_j) mode_j: the shape c standard deviations along mode j.
Shape along_mode(const ShapeSpace& space, std::size_t mode, double deviations);

}  // namespace ism
