// Barycentric coordinates of a surface point inside one face of the same mesh, as an
// exact homogeneous triple (the doubles stored in the point, never re-rounded beyond
// one subtraction for edge points), for exact orientation tests inside that face.
//
// Used by the partition refinement and its certificate: a refined face is a real piece
// of its original face exactly when its three corners, written in the original face's
// barycentric coordinates, have det[p, q, r] > 0 (kernel/predicates.h,
// orientation_3_origin), because the original face's corners are e0, e1, e2 in
// face_corners order and det[e0, e1, e2] = 1.
#pragma once

#include <array>
#include <optional>

#include "kernel/kernels.h"
#include "kernel/mesh.h"
#include "kernel/surface_point.h"

namespace ism {

// The point's homogeneous weights over face_corners(f, mesh), or nothing when the point
// does not lie on the closed face f (a vertex that is no corner of f, an edge that is
// no side of f, a face point of another face). Weights of an edge point are (1 - t, t)
// on its two corners and exactly 0 on the third, so it lies exactly on that side.
std::optional<Point_3> barycentric_in_face(const SurfacePoint& p, Face_index f, const Mesh& mesh);

// The same weights as exact rationals normalized to sum one (an edge point's 1 - t
// is exact here), or nothing when the point does not lie on the closed face f. For
// constructions that are rounded once (refinement split points) and for exact
// orientation of refined faces.
std::optional<std::array<Exact_rational, 3>> exact_barycentric_in_face(const SurfacePoint& p, Face_index f,
                                                                        const Mesh& mesh);

// The sign of det[p, q, r] of three exact barycentric triples: positive exactly when
// the triangle p, q, r is positively oriented inside the face they are written in.
CGAL::Sign exact_orientation_in_face(const std::array<Exact_rational, 3>& p, const std::array<Exact_rational, 3>& q,
                                     const std::array<Exact_rational, 3>& r);

}  // namespace ism
