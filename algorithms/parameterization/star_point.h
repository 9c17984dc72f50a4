// Deciding exactly whether a closed mesh is star-shaped (Alexa 2002, section 3.2.1):
// the kernel is the intersection of the open inner half-spaces of all face planes;
// the mesh is star-shaped when it is not empty. We decide it with an exact linear
// program (CGAL's QP solver over Gmpzf): maximize t subject to
//     n_f . p + t <= n_f . a_f   for every face f (n_f = outward normal, a_f a corner),
//     t <= 1,
// whose coefficients are computed exactly from the input doubles. The kernel is
// non-empty exactly when the optimum t is positive.
#pragma once

#include <optional>

#include "kernel/kernels.h"
#include "kernel/mesh.h"

namespace ism {

struct StarPointResult {
  bool star_shaped = false;       // exact decision
  std::optional<Point_3> point;  // a double point strictly inside the kernel, verified exactly
};

// \pre mesh is closed and consistently oriented; faces may point inwards or outwards
//      (the orientation is taken from the sign of the enclosed volume).
StarPointResult find_star_point(const Mesh& mesh);

// Whether p lies strictly on the inner side of every face plane (exact).
bool is_star_point(const Mesh& mesh, const Point_3& p);

// +1 when the faces point outwards (positive enclosed volume), -1 inwards, 0 for a
// zero volume. Exact.
int volume_sign(const Mesh& mesh);

}  // namespace ism
