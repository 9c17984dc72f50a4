// Small helpers shared by the vertex paths: Eigen views of points, each morph vertex's
// share of the mesh's area on A and on B, and the pinned and free vertices of the
// paths that solve for a frame (ARAP, Laplacian).
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "algorithms/morph/morph.h"

namespace ism {

inline Eigen::Vector3d to_eigen(const Point_3& p) { return {p.x(), p.y(), p.z()}; }
inline Point_3 to_point(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// Per vertex: a third of the areas of its triangles, on A plus on B, halved (lumped
// mass of the mean of the two shapes). Doubles: weights of a fit, not decisions.
std::vector<double> vertex_area_weights(const MorphMesh& morph);

// The unknowns of a frame solve whose energy sees no translation: one vertex per
// connected component of `links` is pinned (its lowest index), and so is every vertex
// on no link; the others get consecutive rows.
struct FreeVertices {
  std::vector<Index> pinned;
  std::vector<long> row;  // per vertex: its row among the free ones, or -1
  std::size_t count = 0;  // free vertices
};
FreeVertices pin_one_per_component(std::size_t vertices, const std::vector<std::pair<Index, Index>>& links);

// Puts each pinned vertex at position(v) in `frame` and returns the n x 3 matrix of
// those positions (zero rows for the free vertices), for the solve's right-hand side.
template <class Position>
Eigen::MatrixXd place_pinned(const FreeVertices& free, Position&& position, std::vector<Point_3>& frame) {
  Eigen::MatrixXd pinned = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(frame.size()), 3);
  for (Index v : free.pinned) {
    const Eigen::Vector3d x = position(v);
    pinned.row(v) = x.transpose();
    frame[v] = to_point(x);
  }
  return pinned;
}

// Puts each free vertex at its row of the solution x.
void place_free(const FreeVertices& free, const Eigen::MatrixXd& x, std::vector<Point_3>& frame);

}  // namespace ism
