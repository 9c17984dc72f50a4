#include "algorithms/morph/polar_decomposition.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>

namespace ism {

PolarDecomposition polar_decomposition(const Eigen::Matrix3d& m) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d u = svd.matrixU();
  Eigen::Vector3d s = svd.singularValues();
  const Eigen::Matrix3d& v = svd.matrixV();
  if ((u * v.transpose()).determinant() < 0) {
    u.col(2) = -u.col(2);
    s(2) = -s(2);
  }
  PolarDecomposition p;
  p.rotation = u * v.transpose();
  p.stretch = v * s.asDiagonal() * v.transpose();
  const Eigen::AngleAxisd aa(p.rotation);
  p.angle = aa.angle();
  p.axis = aa.axis();
  return p;
}

Eigen::Matrix3d interpolated_transform(const PolarDecomposition& p, double t) {
  if (t == 0.0) return Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(t * p.angle, p.axis).toRotationMatrix();
  return rotation * ((1.0 - t) * Eigen::Matrix3d::Identity() + t * p.stretch);
}

}  // namespace ism
