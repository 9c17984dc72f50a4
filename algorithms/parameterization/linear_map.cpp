#include "algorithms/parameterization/linear_map.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <cmath>

namespace ism {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;
using Matrix2 = Eigen::Matrix<double, Eigen::Dynamic, 2>;
using Matrix2x = Eigen::Matrix<long double, Eigen::Dynamic, 2>;

constexpr int refinement_steps = 2;

template <class Solver>
bool solve_refined(Solver& solver, const SparseMatrix& a, const Matrix2& b, Matrix2& x) {
  solver.compute(a);
  if (solver.info() != Eigen::Success) return false;
  x = solver.solve(b);
  if (solver.info() != Eigen::Success) return false;
  const Eigen::SparseMatrix<long double> a_ext = a.cast<long double>();
  const Matrix2x b_ext = b.cast<long double>();
  for (int step = 0; step < refinement_steps; ++step) {
    const Matrix2x residual = b_ext - a_ext * x.cast<long double>();
    const Matrix2 correction = solver.solve(residual.cast<double>());
    x = (x.cast<long double>() + correction.cast<long double>()).cast<double>();
  }
  return x.allFinite();
}

}  // namespace

LinearMapResult solve_linear_map(const Mesh& mesh, const EdgeWeights& weights, bool symmetric,
                                 const std::vector<Point_2>& fixed, const std::vector<bool>& is_fixed) {
  LinearMapResult result;
  result.uv = fixed;
  std::vector<int> unknown(mesh.number_of_vertices(), -1);
  int n = 0;
  for (Vertex_index v : mesh.vertices()) {
    if (!is_fixed[v.idx()]) unknown[v.idx()] = n++;
  }
  if (n == 0) {
    result.solved = true;
    return result;
  }
  std::vector<Eigen::Triplet<double>> entries;
  Matrix2 rhs = Matrix2::Zero(n, 2);
  for (Vertex_index v : mesh.vertices()) {
    const int i = unknown[v.idx()];
    if (i < 0) continue;
    double diagonal = 0;
    for (Halfedge_index h : CGAL::halfedges_around_source(v, mesh)) {
      const double w = weights.weight[h.idx()];
      if (!std::isfinite(w)) {
        result.failure = "non-finite weight on an edge at vertex " + std::to_string(v.idx()) +
                         " (degenerate triangle?)";
        return result;
      }
      const Vertex_index u = mesh.target(h);
      diagonal += w;
      if (unknown[u.idx()] >= 0) {
        entries.emplace_back(i, unknown[u.idx()], -w);
      } else {
        rhs(i, 0) += w * fixed[u.idx()].x();
        rhs(i, 1) += w * fixed[u.idx()].y();
      }
    }
    entries.emplace_back(i, i, diagonal);
  }
  SparseMatrix a(n, n);
  a.setFromTriplets(entries.begin(), entries.end());
  Matrix2 x;
  bool ok = false;
  if (symmetric) {
    Eigen::SimplicialLDLT<SparseMatrix> ldlt;
    ok = solve_refined(ldlt, a, rhs, x);
  }
  if (!ok) {
    Eigen::SparseLU<SparseMatrix> lu;
    a.makeCompressed();
    ok = solve_refined(lu, a, rhs, x);
  }
  if (!ok) {
    result.failure = "the linear system is singular or the solution is not finite";
    return result;
  }
  for (Vertex_index v : mesh.vertices()) {
    const int i = unknown[v.idx()];
    if (i >= 0) result.uv[v.idx()] = Point_2(x(i, 0), x(i, 1));
  }
  result.solved = true;
  return result;
}

}  // namespace ism
