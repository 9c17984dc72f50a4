#include "algorithms/morph/polar_path.h"

#include <Eigen/Eigenvalues>

#include "algorithms/morph/morph_geometry.h"
#include "algorithms/morph/polar_decomposition.h"

namespace ism {
namespace {

// The pseudo-inverse of a symmetric positive semi-definite 3x3 matrix: a flat A (a
// planar disk) leaves its normal direction free, and M then sends it to zero.
Eigen::Matrix3d pseudo_inverse(const Eigen::Matrix3d& d) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(d);
  const Eigen::Vector3d& values = eig.eigenvalues();
  const double largest = values.cwiseAbs().maxCoeff();
  Eigen::Vector3d inverse = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k)
    if (values(k) > 1e-12 * largest) inverse(k) = 1.0 / values(k);
  return eig.eigenvectors() * inverse.asDiagonal() * eig.eigenvectors().transpose();
}

class PolarPaths : public VertexPaths {
 public:
  explicit PolarPaths(const MorphMesh& morph) : VertexPaths(morph) {
    const std::size_t n = morph.on_a.size();
    std::vector<double> w = vertex_area_weights(morph);
    double total = 0;
    for (double x : w) total += x;
    if (!(total > 0)) w.assign(n, 1.0), total = static_cast<double>(n);
    centre_a_.setZero();
    centre_b_.setZero();
    for (std::size_t i = 0; i < n; ++i) {
      centre_a_ += w[i] * to_eigen(morph.on_a[i]);
      centre_b_ += w[i] * to_eigen(morph.on_b[i]);
    }
    centre_a_ /= total;
    centre_b_ /= total;
    Eigen::Matrix3d cross = Eigen::Matrix3d::Zero(), spread = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d a = to_eigen(morph.on_a[i]) - centre_a_, b = to_eigen(morph.on_b[i]) - centre_b_;
      cross += w[i] * b * a.transpose();
      spread += w[i] * a * a.transpose();
    }
    const Eigen::Matrix3d m = cross * pseudo_inverse(spread);
    polar_ = polar_decomposition(m);
    residual_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      residual_[i] = to_eigen(morph.on_b[i]) - centre_b_ - m * (to_eigen(morph.on_a[i]) - centre_a_);
  }

 protected:
  std::vector<Point_3> inner_frame(double t) const override {
    const Eigen::Matrix3d a_t = interpolated_transform(polar_, t);
    const Eigen::Vector3d centre = (1.0 - t) * centre_a_ + t * centre_b_;
    std::vector<Point_3> frame;
    frame.reserve(morph_.on_a.size());
    for (std::size_t i = 0; i < morph_.on_a.size(); ++i)
      frame.push_back(to_point(a_t * (to_eigen(morph_.on_a[i]) - centre_a_) + centre + t * residual_[i]));
    return frame;
  }

 private:
  Eigen::Vector3d centre_a_, centre_b_;
  PolarDecomposition polar_;
  std::vector<Eigen::Vector3d> residual_;
};

}  // namespace

std::unique_ptr<VertexPaths> make_polar_paths(const MorphMesh& morph) { return std::make_unique<PolarPaths>(morph); }

}  // namespace ism
