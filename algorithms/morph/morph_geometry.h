// Small geometric helpers shared by the vertex paths: Eigen views of points, and each
// morph vertex's share of the mesh's area on A and on B.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "algorithms/morph/morph.h"

namespace ism {

inline Eigen::Vector3d to_eigen(const Point_3& p) { return {p.x(), p.y(), p.z()}; }
inline Point_3 to_point(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// Per vertex: a third of the areas of its triangles, on A plus on B, halved (lumped
// mass of the mean of the two shapes). Doubles: weights of a fit, not decisions.
std::vector<double> vertex_area_weights(const MorphMesh& morph);

}  // namespace ism
