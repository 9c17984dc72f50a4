// SurfacePoint: a point on a mesh, held combinatorially so that it stays exact.
//
// A point is one of
//  - a vertex v;
//  - a point on halfedge h at parameter t in [0, 1]: (1 - t) source(h) + t target(h);
//  - a point in face f with homogeneous barycentric weights (w0, w1, w2) >= 0, not all
//    zero, over the corners of f in the order target(halfedge(f)), then following
//    next(): the position is (w0 p0 + w1 p1 + w2 p2) / (w0 + w1 + w2).
// Homogeneous weights make a double-valued point exact without requiring that three
// doubles sum to exactly one; FT = Exact_rational holds constructed points (crossings)
// exactly. exact_position_3 evaluates the position without any rounding.
#pragma once

#include <array>
#include <variant>

#include "kernel/kernels.h"
#include "kernel/mesh.h"

namespace ism {

template <class FT>
struct BasicSurfacePoint {
  struct OnVertex {
    Vertex_index vertex;
  };
  struct OnEdge {
    Halfedge_index halfedge;
    FT t;
  };
  struct InFace {
    Face_index face;
    std::array<FT, 3> weights;
  };
  std::variant<OnVertex, OnEdge, InFace> where;

  static BasicSurfacePoint on_vertex(Vertex_index v) { return {OnVertex{v}}; }
  static BasicSurfacePoint on_edge(Halfedge_index h, FT t) { return {OnEdge{h, t}}; }
  static BasicSurfacePoint in_face(Face_index f, FT w0, FT w1, FT w2) {
    return {InFace{f, {w0, w1, w2}}};
  }

  bool is_vertex() const { return std::holds_alternative<OnVertex>(where); }
  bool is_edge() const { return std::holds_alternative<OnEdge>(where); }
  bool is_face() const { return std::holds_alternative<InFace>(where); }
};

using SurfacePoint = BasicSurfacePoint<double>;
using ExactSurfacePoint = BasicSurfacePoint<Exact_rational>;

// Whether the point names a valid element of `mesh` with admissible parameters
// (t in [0, 1]; weights non-negative, finite, not all zero). Checked exactly.
bool is_valid(const SurfacePoint& p, const Mesh& mesh);
bool is_valid(const ExactSurfacePoint& p, const Mesh& mesh);

// The exact position of the point. \pre is_valid(p, mesh).
Exact_point_3 exact_position_3(const SurfacePoint& p, const Mesh& mesh);
Exact_point_3 exact_position_3(const ExactSurfacePoint& p, const Mesh& mesh);

// The position rounded to doubles (for output and energies only).
Point_3 position_3(const SurfacePoint& p, const Mesh& mesh);

}  // namespace ism
