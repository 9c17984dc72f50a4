// Vertex paths of a morph (Alexa 2002, section 5): how each vertex of the morph mesh
// (algorithms/morph/morph.h) travels from its place on A to its place on B.
//
//  - linear: (1 - t) a + t b (section 5.1). Shrinks and self-intersects on rotations.
//  - polar: one least-squares affine map of the whole shape, interpolated by its polar
//    decomposition, plus the linear residual (section 5.2; Shoemake and Duff 1992).
//  - arap: as-rigid-as-possible (section 5.3; Alexa, Cohen-Or and Levin 2000) adapted to
//    surfaces: every triangle's ideal transform is interpolated by its polar
//    decomposition and the frame is the least-squares fit of all of them.
//  - laplacian: Laplacian coordinates interpolated per vertex by its own transition
//    times (section 5.7.1), for local morphs (algorithms/morph/laplacian_path.h); with
//    every vertex on [0, 1], as make_vertex_paths builds it, it is the linear path.
//
// Every path gives A's shape at t = 0 and B's at t = 1 bit for bit (morph.on_a and
// morph.on_b themselves); in between a path is a deterministic function of t.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/morph/morph.h"

namespace ism {

enum class VertexPathKind { linear, polar, arap, laplacian };

std::optional<VertexPathKind> parse_vertex_path(const std::string& name);
const char* to_string(VertexPathKind kind);

class VertexPaths {
 public:
  virtual ~VertexPaths() = default;
  // The frame at time t. \throw PreconditionError unless 0 <= t <= 1.
  std::vector<Point_3> frame(double t) const;

 protected:
  explicit VertexPaths(const MorphMesh& morph) : morph_(morph) {}
  // \pre 0 < t < 1.
  virtual std::vector<Point_3> inner_frame(double t) const = 0;
  const MorphMesh& morph_;
};

// Prepared once per morph (the polar path's fit, the ARAP path's factorized system);
// `morph` must outlive the result.
std::unique_ptr<VertexPaths> make_vertex_paths(const MorphMesh& morph, VertexPathKind kind);

}  // namespace ism
