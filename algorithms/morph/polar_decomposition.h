// The polar decomposition M = R S of a 3x3 linear map (R a rotation, S symmetric) and
// the interpolation of M that vertex paths use: A(t) = R^t ((1 - t) I + t S)
// (Shoemake and Duff 1992; Alexa 2002, section 5.2; Alexa, Cohen-Or and Levin 2000).
// The rotation is interpolated by angle about its fixed axis, the stretch linearly, so
// A(0) = I, A(1) = M, and a rigid M is never shrunk on the way, unlike (1 - t) I + t M.
#pragma once

#include <Eigen/Core>

namespace ism {

struct PolarDecomposition {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // det +1
  Eigen::Matrix3d stretch = Eigen::Matrix3d::Identity();   // symmetric
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();         // of the rotation
  double angle = 0.0;                                      // in [0, pi]
};

// From the SVD M = U diag(s) V^T: R = U V^T, S = V diag(s) V^T. When det M < 0 (a
// reflection, which no orientation-preserving map has), the smallest singular
// direction is negated so that R stays a rotation and S takes the reflection.
PolarDecomposition polar_decomposition(const Eigen::Matrix3d& m);

// R^t ((1 - t) I + t S); exactly I at t = 0.
Eigen::Matrix3d interpolated_transform(const PolarDecomposition& p, double t);

}  // namespace ism
