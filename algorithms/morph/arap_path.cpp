#include "algorithms/morph/arap_path.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>

#include "algorithms/morph/morph_geometry.h"
#include "algorithms/morph/polar_decomposition.h"
#include "kernel/error.h"

namespace ism {
namespace {

constexpr double needle_ratio = 1e-8;  // doubled area / longest edge^2 below this: no energy

struct ArapFace {
  std::array<Index, 3> corners;
  double area = 0;
  std::array<Eigen::Vector3d, 3> gradient;  // of each corner's hat function on A's triangle
  PolarDecomposition ideal;                 // of the transform from A's triangle to B's
};

class ArapPaths : public VertexPaths {
 public:
  explicit ArapPaths(const MorphMesh& morph) : VertexPaths(morph) {
    const std::size_t n = morph.on_a.size();
    for (const Triangle& t : morph.triangles) {
      std::optional<ArapFace> face = make_face(t);
      if (face) faces_.push_back(std::move(*face));
    }
    // One pinned vertex per component of the triangles that carry energy, and every
    // vertex on none.
    std::vector<std::pair<Index, Index>> links;
    for (const ArapFace& f : faces_)
      for (int k = 1; k < 3; ++k) links.emplace_back(f.corners[0], f.corners[k]);
    free_ = pin_one_per_component(n, links);
    std::vector<Eigen::Triplet<double>> free_free, free_pinned;
    for (const ArapFace& f : faces_) {
      for (int i = 0; i < 3; ++i) {
        const long r = free_.row[f.corners[i]];
        if (r < 0) continue;
        for (int k = 0; k < 3; ++k) {
          const double value = f.area * f.gradient[i].dot(f.gradient[k]);
          const long c = free_.row[f.corners[k]];
          if (c >= 0) {
            free_free.emplace_back(r, c, value);
          } else {
            free_pinned.emplace_back(r, static_cast<long>(f.corners[k]), value);
          }
        }
      }
    }
    const auto size = static_cast<Eigen::Index>(free_.count);
    Eigen::SparseMatrix<double> laplacian(size, size);
    laplacian.setFromTriplets(free_free.begin(), free_free.end());
    coupling_.resize(size, static_cast<Eigen::Index>(n));
    coupling_.setFromTriplets(free_pinned.begin(), free_pinned.end());
    if (free_.count > 0) {
      solver_.compute(laplacian);
      if (solver_.info() != Eigen::Success)
        throw PreconditionError("arap vertex paths: the cotangent Laplacian of A's shape cannot be factorized");
    }
  }

 protected:
  std::vector<Point_3> inner_frame(double t) const override {
    const std::size_t n = morph_.on_a.size();
    // Returns a vector, not an Eigen expression over the temporaries of to_eigen.
    const auto linear = [&](Index v) -> Eigen::Vector3d {
      return (1.0 - t) * to_eigen(morph_.on_a[v]) + t * to_eigen(morph_.on_b[v]);
    };
    std::vector<Point_3> frame(n);
    const Eigen::MatrixXd pinned = place_pinned(free_, linear, frame);
    if (free_.count == 0) return frame;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(free_.count), 3);
    for (const ArapFace& f : faces_) {
      const Eigen::Matrix3d transform = interpolated_transform(f.ideal, t);
      for (int k = 0; k < 3; ++k) {
        const long r = free_.row[f.corners[k]];
        if (r >= 0) rhs.row(r) += (f.area * (transform * f.gradient[k])).transpose();
      }
    }
    rhs -= coupling_ * pinned;
    const Eigen::MatrixXd x = solver_.solve(rhs);
    if (solver_.info() != Eigen::Success) throw PreconditionError("arap vertex paths: the solve failed");
    place_free(free_, x, frame);
    return frame;
  }

 private:
  std::optional<ArapFace> make_face(const Triangle& t) const {
    std::array<Eigen::Vector3d, 3> a, b;
    for (int k = 0; k < 3; ++k) {
      a[k] = to_eigen(morph_.on_a[t[k]]);
      b[k] = to_eigen(morph_.on_b[t[k]]);
    }
    const Eigen::Vector3d e1 = a[1] - a[0], e2 = a[2] - a[0];
    const Eigen::Vector3d normal = e1.cross(e2);
    const double doubled_area = normal.norm();
    const double longest = std::max({e1.squaredNorm(), e2.squaredNorm(), (a[2] - a[1]).squaredNorm()});
    if (!(doubled_area > needle_ratio * longest) || !std::isfinite(doubled_area)) return std::nullopt;
    ArapFace f;
    f.corners = {t[0], t[1], t[2]};
    f.area = 0.5 * doubled_area;
    const Eigen::Vector3d unit = normal / doubled_area;
    for (int k = 0; k < 3; ++k) f.gradient[k] = unit.cross(a[(k + 2) % 3] - a[(k + 1) % 3]) / doubled_area;
    const Eigen::Vector3d f1 = b[1] - b[0], f2 = b[2] - b[0];
    const Eigen::Vector3d normal_b = f1.cross(f2);
    const double doubled_b = normal_b.norm();
    Eigen::Matrix3d from, to;
    from << e1, e2, normal / std::sqrt(doubled_area);
    to << f1, f2, (doubled_b > 0 ? Eigen::Vector3d(normal_b / std::sqrt(doubled_b)) : Eigen::Vector3d::Zero());
    f.ideal = polar_decomposition(to * from.inverse());
    return f;
  }

  std::vector<ArapFace> faces_;
  FreeVertices free_;
  Eigen::SparseMatrix<double> coupling_;  // free rows x all vertices (pinned columns only)
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;
};

}  // namespace

std::unique_ptr<VertexPaths> make_arap_paths(const MorphMesh& morph) { return std::make_unique<ArapPaths>(morph); }

}  // namespace ism
