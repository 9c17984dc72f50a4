#include "experiments/stress/feature_choice.h"

#include <algorithm>
#include <cmath>
#include <queue>

#include "kernel/error.h"
#include "kernel/topology.h"

namespace ism::experiments {
namespace {

// Lowers `distance` to the edge-graph distance from `source` where that is shorter.
void relax_from(const Mesh& mesh, Vertex_index source, std::vector<double>& distance) {
  using Entry = std::pair<double, std::uint32_t>;  // (distance, vertex): ties by index
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  distance[source.idx()] = 0;
  queue.emplace(0.0, source.idx());
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > distance[v]) continue;
    if (mesh.halfedge(Vertex_index(v)) == Halfedge_index()) continue;  // an unreferenced vertex has no edge
    for (Halfedge_index h : CGAL::halfedges_around_source(Vertex_index(v), mesh)) {
      const Vertex_index w = mesh.target(h);
      const double next = d + std::sqrt(CGAL::squared_distance(mesh.point(Vertex_index(v)), mesh.point(w)));
      if (next < distance[w.idx()]) distance[w.idx()] = next, queue.emplace(next, w.idx());
    }
  }
}

// The lowest-index vertex of largest distance among those on an edge, an unreached
// one (another component) first. \throw PreconditionError when every such vertex is
// chosen already (distance 0).
std::uint32_t farthest(const Mesh& mesh, const std::vector<double>& distance) {
  std::uint32_t best = 0;
  double best_distance = 0;
  for (std::uint32_t v = 0; v < distance.size(); ++v)
    if (mesh.halfedge(Vertex_index(v)) != Halfedge_index() && distance[v] > best_distance)
      best_distance = distance[v], best = v;
  if (!(best_distance > 0)) throw PreconditionError("farthest_point_vertices: more features than vertices on edges");
  return best;
}

}  // namespace

std::vector<std::uint32_t> farthest_point_vertices(const Mesh& a, std::size_t count) {
  if (count > a.number_of_vertices()) throw PreconditionError("farthest_point_vertices: more features than vertices");
  std::vector<std::uint32_t> chosen;
  if (count == 0) return chosen;
  // The first vertex on an edge stands in for vertex 0 when vertex 0 is unreferenced.
  std::uint32_t start = 0;
  while (start < a.number_of_vertices() && a.halfedge(Vertex_index(start)) == Halfedge_index()) ++start;
  if (start == a.number_of_vertices()) throw PreconditionError("farthest_point_vertices: the mesh has no edge");
  std::vector<double> distance(a.number_of_vertices(), HUGE_VAL);
  relax_from(a, Vertex_index(start), distance);
  chosen.push_back(farthest(a, distance));
  std::fill(distance.begin(), distance.end(), HUGE_VAL);
  while (true) {
    relax_from(a, Vertex_index(chosen.back()), distance);
    if (chosen.size() == count) break;
    chosen.push_back(farthest(a, distance));
  }
  return chosen;
}

std::size_t stress_feature_count(long long genus) { return static_cast<std::size_t>(2 * std::max(0LL, genus) + 4); }

FeaturePairs stress_features(const Mesh& a, const Mesh& b, const GroundTruth& truth) {
  const std::vector<std::uint32_t> on_a = farthest_point_vertices(a, stress_feature_count(genus(a)));
  if (on_a.size() > b.number_of_vertices()) throw PreconditionError("stress_features: B has too few vertices");
  std::vector<char> taken(b.number_of_vertices(), 0);
  FeaturePairs pairs;
  for (std::uint32_t ia : on_a) {
    const Point_3& target = truth.a_to_b[ia];
    std::uint32_t best = 0;
    double best_distance = HUGE_VAL;
    for (Vertex_index v : b.vertices())
      if (!taken[v.idx()] && b.halfedge(v) != Halfedge_index()) {
        const double d = CGAL::squared_distance(b.point(v), target);
        if (d < best_distance) best_distance = d, best = v.idx();
      }
    if (best_distance == HUGE_VAL) throw PreconditionError("stress_features: B has too few vertices on edges");
    taken[best] = 1;
    pairs.emplace_back(ia, best);
  }
  return pairs;
}

}  // namespace ism::experiments
