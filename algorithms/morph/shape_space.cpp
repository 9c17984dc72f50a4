#include "algorithms/morph/shape_space.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "algorithms/transfer/transfer.h"
#include "kernel/error.h"

namespace ism {

Shape reference_shape(const InterSurfaceMap& map) {
  Shape out;
  out.reserve(3 * map.mesh_a.points.size());
  for (const Point_3& p : map.mesh_a.points) out.insert(out.end(), {p.x(), p.y(), p.z()});
  return out;
}

Shape resampled_shape(const InterSurfaceMap& map) {
  Shape b;
  b.reserve(3 * map.mesh_b.points.size());
  for (const Point_3& p : map.mesh_b.points) b.insert(b.end(), {p.x(), p.y(), p.z()});
  return transfer_vertex_values(map, MapSide::b, b, 3);
}

Shape blend_shapes(const std::vector<Shape>& shapes, const std::vector<double>& weights) {
  if (shapes.empty() || shapes.size() != weights.size())
    throw PreconditionError("blend_shapes: needs one weight per shape (" + std::to_string(shapes.size()) + " shapes, " +
                            std::to_string(weights.size()) + " weights)");
  Shape out(shapes[0].size(), 0.0);
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    if (shapes[i].size() != out.size()) throw PreconditionError("blend_shapes: shapes of different sizes");
    for (std::size_t c = 0; c < out.size(); ++c) out[c] += weights[i] * shapes[i][c];
  }
  return out;
}

ShapeSpace principal_shapes(const std::vector<Shape>& shapes) {
  if (shapes.empty()) throw PreconditionError("principal_shapes: no shapes");
  const std::size_t k = shapes.size(), n = shapes[0].size();
  for (const Shape& s : shapes)
    if (s.size() != n) throw PreconditionError("principal_shapes: shapes of different sizes");
  ShapeSpace space;
  space.mean = blend_shapes(shapes, std::vector<double>(k, 1.0 / static_cast<double>(k)));
  if (k < 2) return space;
  Eigen::MatrixXd x(n, k);
  for (std::size_t j = 0; j < k; ++j)
    for (std::size_t c = 0; c < n; ++c) x(c, j) = shapes[j][c] - space.mean[c];
  const Eigen::MatrixXd gram = x.transpose() * x;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(gram);
  const Eigen::VectorXd& values = eig.eigenvalues();  // increasing
  const double largest = values.maxCoeff();
  // Centring in doubles leaves roundoff even between equal shapes: a mode must also
  // stand above 1e-20 of the shapes' squared size (1e-10 of their norm).
  double size = 0;
  for (const Shape& shape : shapes)
    for (double v : shape) size += v * v;
  // Centring leaves rank k - 1 at most; eigenvalues come in increasing order.
  for (Eigen::Index j = values.size() - 1; j >= 0 && space.modes.size() + 1 < k; --j) {
    if (!(values(j) > 1e-12 * largest) || !(values(j) > 1e-20 * size)) break;
    Eigen::VectorXd mode = x * eig.eigenvectors().col(j) / std::sqrt(values(j));
    Eigen::Index strongest = 0;
    for (Eigen::Index c = 1; c < mode.size(); ++c)
      if (std::abs(mode(c)) > std::abs(mode(strongest))) strongest = c;
    if (mode(strongest) < 0) mode = -mode;
    space.modes.emplace_back(mode.data(), mode.data() + mode.size());
    space.variances.push_back(values(j) / static_cast<double>(k - 1));
  }
  return space;
}

Shape along_mode(const ShapeSpace& space, std::size_t mode, double deviations) {
  if (mode >= space.modes.size()) throw PreconditionError("along_mode: no mode " + std::to_string(mode));
  Shape out = space.mean;
  const double scale = deviations * std::sqrt(space.variances[mode]);
  for (std::size_t c = 0; c < out.size(); ++c) out[c] += scale * space.modes[mode][c];
  return out;
}

}  // namespace ism
