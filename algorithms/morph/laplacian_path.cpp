#include "algorithms/morph/laplacian_path.h"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <set>

#include "algorithms/morph/morph_geometry.h"
#include "kernel/error.h"

namespace ism {
namespace {

class LaplacianPaths : public VertexPaths {
 public:
  LaplacianPaths(const MorphMesh& morph, TransitionTimes times) : VertexPaths(morph), times_(std::move(times)) {
    const std::size_t n = morph.on_a.size();
    std::set<std::pair<Index, Index>> edges;
    for (const Triangle& t : morph.triangles)
      for (int k = 0; k < 3; ++k) edges.insert({std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])});
    edges_.assign(edges.begin(), edges.end());
    free_ = pin_one_per_component(n, edges_);
    // L split by columns: L_f (the free vertices) and L_p (the pinned ones), every row.
    std::vector<Eigen::Triplet<double>> to_free, to_pinned;
    const auto add = [&](Index r, Index c, double value) {
      if (free_.row[c] >= 0) {
        to_free.emplace_back(static_cast<long>(r), free_.row[c], value);
      } else {
        to_pinned.emplace_back(static_cast<long>(r), static_cast<long>(c), value);
      }
    };
    for (const auto& [u, v] : edges_) {
      add(u, u, 1.0);
      add(v, v, 1.0);
      add(u, v, -1.0);
      add(v, u, -1.0);
    }
    const auto rows = static_cast<Eigen::Index>(n), size = static_cast<Eigen::Index>(free_.count);
    free_columns_.resize(rows, size);
    free_columns_.setFromTriplets(to_free.begin(), to_free.end());
    pinned_columns_.resize(rows, rows);
    pinned_columns_.setFromTriplets(to_pinned.begin(), to_pinned.end());
    if (free_.count > 0) {
      // Least squares: interpolated coordinates of vertices on different schedules are
      // not the coordinates of any shape, and an exact solve would pile the mismatch
      // onto the pinned vertices.
      const Eigen::SparseMatrix<double> normal = free_columns_.transpose() * free_columns_;
      solver_.compute(normal);
      if (solver_.info() != Eigen::Success)
        throw PreconditionError("laplacian vertex paths: the graph Laplacian cannot be factorized");
    }
  }

 protected:
  std::vector<Point_3> inner_frame(double t) const override {
    const std::size_t n = morph_.on_a.size();
    std::vector<double> s(n);
    for (std::size_t v = 0; v < n; ++v) {
      const double span = times_.end[v] - times_.start[v];
      s[v] = span > 0 ? std::clamp((t - times_.start[v]) / span, 0.0, 1.0) : (t >= times_.end[v] ? 1.0 : 0.0);
    }
    // Each vertex on its own local linear path: the pinned ones, and the shape whose
    // Laplacian coordinates are interpolated (a vertex's coordinate at its own time).
    const auto local = [&](Index v) -> Eigen::Vector3d {
      return (1.0 - s[v]) * to_eigen(morph_.on_a[v]) + s[v] * to_eigen(morph_.on_b[v]);
    };
    std::vector<Point_3> frame(n);
    const Eigen::MatrixXd pinned = place_pinned(free_, local, frame);
    if (free_.count == 0) return frame;
    Eigen::MatrixXd coordinates = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), 3);
    for (const auto& [u, v] : edges_) {
      // d_u gains (x_u - x_v) at u's time, d_v gains (x_v - x_u) at v's time.
      const Eigen::Vector3d a = to_eigen(morph_.on_a[u]) - to_eigen(morph_.on_a[v]);
      const Eigen::Vector3d b = to_eigen(morph_.on_b[u]) - to_eigen(morph_.on_b[v]);
      coordinates.row(u) += ((1.0 - s[u]) * a + s[u] * b).transpose();
      coordinates.row(v) -= ((1.0 - s[v]) * a + s[v] * b).transpose();
    }
    const Eigen::MatrixXd rhs = free_columns_.transpose() * (coordinates - pinned_columns_ * pinned);
    const Eigen::MatrixXd x = solver_.solve(rhs);
    if (solver_.info() != Eigen::Success) throw PreconditionError("laplacian vertex paths: the solve failed");
    place_free(free_, x, frame);
    return frame;
  }

 private:
  TransitionTimes times_;
  std::vector<std::pair<Index, Index>> edges_;
  FreeVertices free_;
  Eigen::SparseMatrix<double> free_columns_, pinned_columns_;  // L = [L_f L_p] by columns
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;
};

}  // namespace

TransitionTimes uniform_times(std::size_t vertices) {
  return {std::vector<double>(vertices, 0.0), std::vector<double>(vertices, 1.0)};
}

TransitionTimes times_from_mesh_a(const InterSurfaceMap& map, const std::vector<double>& start,
                                  const std::vector<double>& end) {
  if (start.size() != map.mesh_a.points.size() || end.size() != start.size())
    throw PreconditionError("times_from_mesh_a: one start and one end per vertex of A");
  TransitionTimes out;
  for (const MapNode& node : map.nodes) {
    const WeightedCorners c = weighted_corners(node.on_a, map.mesh_a.triangles);
    double sum = 0, s = 0, e = 0;
    for (int k = 0; k < c.count; ++k) sum += c.weights[k];
    for (int k = 0; k < c.count; ++k) {
      s += c.weights[k] / sum * start[c.vertices[k]];
      e += c.weights[k] / sum * end[c.vertices[k]];
    }
    out.start.push_back(std::clamp(s, 0.0, 1.0));
    out.end.push_back(std::clamp(std::max(e, s), 0.0, 1.0));
  }
  return out;
}

std::pair<std::vector<double>, std::vector<double>> schedule_grown_from(const MapMesh& a,
                                                                        const std::vector<Index>& seeds,
                                                                        double window) {
  const std::size_t n = a.points.size();
  if (!(window > 0.0 && window <= 1.0)) throw PreconditionError("schedule_grown_from: the window must lie in (0, 1]");
  if (seeds.empty()) throw PreconditionError("schedule_grown_from: no seed vertex");
  std::vector<std::vector<std::pair<Index, double>>> next(n);
  for (const Triangle& t : a.triangles)
    for (int k = 0; k < 3; ++k) {
      const Index u = t[k], v = t[(k + 1) % 3];
      const double length = std::sqrt(CGAL::squared_distance(a.points[u], a.points[v]));
      next[u].emplace_back(v, length);
      next[v].emplace_back(u, length);
    }
  // Dijkstra from all seeds at once; lengths only order the spread, they decide nothing.
  const double unreached = std::numeric_limits<double>::infinity();
  std::vector<double> distance(n, unreached);
  std::priority_queue<std::pair<double, Index>, std::vector<std::pair<double, Index>>, std::greater<>> queue;
  for (Index s : seeds) {
    if (s >= n) throw PreconditionError("schedule_grown_from: seed " + std::to_string(s) + " is not a vertex of A");
    distance[s] = 0.0;
    queue.push({0.0, s});
  }
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > distance[u]) continue;
    for (const auto& [v, length] : next[u])
      if (d + length < distance[v]) queue.push({distance[v] = d + length, v});
  }
  double farthest = 0;
  for (double d : distance)
    if (d != unreached) farthest = std::max(farthest, d);
  std::vector<double> start(n), end(n);
  for (std::size_t v = 0; v < n; ++v) {
    const double f = distance[v] == unreached ? 1.0 : farthest > 0 ? distance[v] / farthest : 0.0;
    start[v] = (1.0 - window) * f;
    end[v] = std::min(1.0, start[v] + window);
  }
  return {start, end};
}

std::unique_ptr<VertexPaths> make_laplacian_paths(const MorphMesh& morph, TransitionTimes times) {
  const std::size_t n = morph.on_a.size();
  if (times.start.size() != n || times.end.size() != n)
    throw PreconditionError("laplacian vertex paths: one start and one end time per vertex");
  for (std::size_t v = 0; v < n; ++v)
    if (!(0.0 <= times.start[v] && times.start[v] <= times.end[v] && times.end[v] <= 1.0))
      throw PreconditionError("laplacian vertex paths: vertex " + std::to_string(v) +
                              " needs 0 <= start <= end <= 1");
  return std::make_unique<LaplacianPaths>(morph, std::move(times));
}

}  // namespace ism
