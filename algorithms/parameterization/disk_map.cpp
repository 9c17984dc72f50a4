#include "algorithms/parameterization/disk_map.h"

#include "algorithms/parameterization/area_preserving.h"
#include "kernel/boundary_loops.h"
#include "algorithms/parameterization/linear_map.h"
#include "algorithms/parameterization/untangle.h"
#include "kernel/error.h"

namespace ism {
namespace {

WeightScheme scheme_of(DiskMethod method) {
  switch (method) {
    case DiskMethod::floater: return WeightScheme::floater;
    case DiskMethod::harmonic: return WeightScheme::cotangent;
    case DiskMethod::eck: return WeightScheme::eck;
    case DiskMethod::mean_value: return WeightScheme::mean_value;
    default: return WeightScheme::uniform;
  }
}

struct Attempt {
  std::vector<Point_2> uv;
  std::string failure;  // empty when a map was produced
};

Attempt attempt(const Mesh& mesh, DiskMethod method, const std::vector<Point_2>& fixed,
                const std::vector<bool>& is_fixed, std::vector<std::string>& log) {
  if (method == DiskMethod::area_preserving) {
    return {area_preserving_map(mesh, fixed, is_fixed), {}};
  }
  const WeightScheme scheme = scheme_of(method);
  const EdgeWeights weights = edge_weights(mesh, scheme);
  if (weights.vertices_with_uniform_fallback > 0) {
    log.push_back(std::string(to_string(method)) + ": " + std::to_string(weights.vertices_with_uniform_fallback) +
                  " vertices had no valid local weights and used uniform ones");
  }
  LinearMapResult solved = solve_linear_map(mesh, weights, is_symmetric(scheme), fixed, is_fixed);
  if (!solved.solved) return {{}, solved.failure};
  return {std::move(solved.uv), {}};
}

// " (e.g. face 12 with corners 3*, 4, 9*)": * marks corners on the fixed boundary.
std::string witness(const Mesh& mesh, std::optional<Face_index> face, const std::vector<bool>& is_fixed) {
  if (!face) return {};
  std::string text = " (e.g. face " + std::to_string(face->idx()) + " with corners";
  const char* separator = " ";
  for (Vertex_index v : face_corners(*face, mesh)) {
    text += separator + std::to_string(v.idx()) + (is_fixed[v.idx()] ? "*" : "");
    separator = ", ";
  }
  return text + ")";
}

}  // namespace

const char* to_string(DiskMethod method) {
  switch (method) {
    case DiskMethod::tutte: return "tutte";
    case DiskMethod::floater: return "floater";
    case DiskMethod::harmonic: return "harmonic";
    case DiskMethod::eck: return "eck";
    case DiskMethod::mean_value: return "meanvalue";
    case DiskMethod::area_preserving: return "area";
  }
  return "?";
}

DiskMethod disk_method_from_string(const std::string& name) {
  for (DiskMethod m : {DiskMethod::tutte, DiskMethod::floater, DiskMethod::harmonic, DiskMethod::eck,
                       DiskMethod::mean_value, DiskMethod::area_preserving}) {
    if (name == to_string(m)) return m;
  }
  throw PreconditionError("unknown disk method '" + name + "' (tutte, floater, harmonic, eck, meanvalue, area)");
}

DiskMap map_to_disk(const Mesh& mesh, const DiskMapOptions& options) {
  const std::vector<std::vector<Vertex_index>> loops = boundary_loops(mesh);
  if (loops.size() != 1) {
    throw PreconditionError("a disk map needs exactly one boundary loop, the mesh has " + std::to_string(loops.size()));
  }
  const std::vector<Point_2> on_boundary = place_boundary(mesh, loops[0], options.boundary);
  std::vector<Point_2> fixed(mesh.number_of_vertices(), Point_2(0, 0));
  std::vector<bool> is_fixed(mesh.number_of_vertices(), false);
  for (std::size_t k = 0; k < loops[0].size(); ++k) {
    fixed[loops[0][k].idx()] = on_boundary[k];
    is_fixed[loops[0][k].idx()] = true;
  }

  std::vector<DiskMethod> chain{options.method};
  if (options.allow_fallback && options.method != DiskMethod::tutte) chain.push_back(DiskMethod::tutte);
  DiskMap result;
  for (DiskMethod method : chain) {
    Attempt a = attempt(mesh, method, fixed, is_fixed, result.fallbacks);
    if (!a.failure.empty()) {
      result.fallbacks.push_back(std::string(to_string(method)) + ": " + a.failure);
      continue;
    }
    result.uv = std::move(a.uv);
    result.method_used = method;
    std::size_t bad = non_positive_faces(mesh, result.uv).size();
    if (bad > 0 && options.allow_fallback) {
      const UntangleReport u = untangle(mesh, result.uv, is_fixed, options.max_untangle_rounds);
      result.fallbacks.push_back(std::string(to_string(method)) + ": " + std::to_string(bad) +
                                 " faces not positive; local untangling moved " + std::to_string(u.moves) +
                                 " vertices, " + std::to_string(u.remaining_non_positive) + " remain" +
                                 witness(mesh, u.first_remaining, is_fixed));
      bad = u.remaining_non_positive;
    }
    result.non_positive_faces = bad;
    result.locally_injective = (bad == 0);
    if (result.locally_injective) return result;
  }
  if (result.uv.empty()) result.uv = fixed;  // no method produced a map at all
  return result;
}

}  // namespace ism
