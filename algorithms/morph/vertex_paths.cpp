#include "algorithms/morph/vertex_paths.h"

#include "algorithms/morph/arap_path.h"
#include "algorithms/morph/laplacian_path.h"
#include "algorithms/morph/polar_path.h"
#include "kernel/error.h"

namespace ism {

std::optional<VertexPathKind> parse_vertex_path(const std::string& name) {
  if (name == "linear") return VertexPathKind::linear;
  if (name == "polar") return VertexPathKind::polar;
  if (name == "arap") return VertexPathKind::arap;
  if (name == "laplacian") return VertexPathKind::laplacian;
  return std::nullopt;
}

const char* to_string(VertexPathKind kind) {
  switch (kind) {
    case VertexPathKind::linear: return "linear";
    case VertexPathKind::polar: return "polar";
    case VertexPathKind::arap: return "arap";
    case VertexPathKind::laplacian: return "laplacian";
  }
  return "unknown";
}

std::vector<Point_3> VertexPaths::frame(double t) const {
  if (!(t >= 0.0 && t <= 1.0)) throw PreconditionError("VertexPaths::frame: t must lie in [0, 1]");
  if (t == 0.0) return morph_.on_a;
  if (t == 1.0) return morph_.on_b;
  return inner_frame(t);
}

namespace {

class LinearPaths : public VertexPaths {
 public:
  explicit LinearPaths(const MorphMesh& morph) : VertexPaths(morph) {}

 protected:
  std::vector<Point_3> inner_frame(double t) const override { return morph_frame(morph_, t); }
};

}  // namespace

std::unique_ptr<VertexPaths> make_vertex_paths(const MorphMesh& morph, VertexPathKind kind) {
  switch (kind) {
    case VertexPathKind::linear: return std::make_unique<LinearPaths>(morph);
    case VertexPathKind::polar: return make_polar_paths(morph);
    case VertexPathKind::arap: return make_arap_paths(morph);
    case VertexPathKind::laplacian: return make_laplacian_paths(morph, uniform_times(morph.on_a.size()));
  }
  throw PreconditionError("make_vertex_paths: unknown path kind");
}

}  // namespace ism
