#include "algorithms/parameterization/untangle.h"

#include <algorithm>

#include "algorithms/parameterization/star_kernel.h"
#include "kernel/predicates.h"
#include "kernel/surface_point.h"

namespace ism {
namespace {

bool is_positive(const Mesh& mesh, Face_index f, const std::vector<Point_2>& uv) {
  const auto c = face_corners(f, mesh);
  return orientation_2(uv[c[0].idx()], uv[c[1].idx()], uv[c[2].idx()]) == Orientation::positive;
}

std::vector<Point_2> ring_of(const Mesh& mesh, Vertex_index v, const std::vector<Point_2>& uv) {
  std::vector<Point_2> ring;
  for (Halfedge_index h : outgoing_halfedges_ccw(mesh, v)) ring.push_back(uv[mesh.target(h).idx()]);
  return ring;
}

}  // namespace

std::vector<Face_index> non_positive_faces(const Mesh& mesh, const std::vector<Point_2>& uv) {
  std::vector<Face_index> bad;
  for (Face_index f : mesh.faces()) {
    if (!is_positive(mesh, f, uv)) bad.push_back(f);
  }
  return bad;
}

UntangleReport untangle(const Mesh& mesh, std::vector<Point_2>& uv, const std::vector<bool>& is_fixed,
                        int max_rounds) {
  // A bad face whose free corners all have empty kernels needs a neighbour to move
  // first: when a round makes no move, the candidates grow by one ring, up to
  // max_extra_rings rings around the bad faces.
  constexpr int max_extra_rings = 4;
  UntangleReport report;
  std::vector<Face_index> bad = non_positive_faces(mesh, uv);
  int rings = 0;
  while (!bad.empty() && report.rounds < static_cast<std::size_t>(max_rounds)) {
    ++report.rounds;
    std::vector<Vertex_index> candidates;
    for (Face_index f : bad) {
      for (Vertex_index v : face_corners(f, mesh)) candidates.push_back(v);
    }
    for (int ring = 0; ring < rings; ++ring) {
      const std::size_t n = candidates.size();
      for (std::size_t i = 0; i < n; ++i) {
        for (Vertex_index u : CGAL::vertices_around_target(mesh.halfedge(candidates[i]), mesh)) candidates.push_back(u);
      }
    }
    candidates.erase(std::remove_if(candidates.begin(), candidates.end(),
                                    [&](Vertex_index v) { return is_fixed[v.idx()] || mesh.is_border(v); }),
                     candidates.end());
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    std::size_t moves_this_round = 0;
    for (Vertex_index v : candidates) {
      const std::vector<Point_2> ring = ring_of(mesh, v, uv);
      const bool valid = is_inside_star_kernel(uv[v.idx()], ring);
      if (valid && rings == 0) continue;  // nothing to repair here
      // With rings > 0, valid neighbours are re-centred in their kernels too, which
      // keeps their faces positive and may open room for a stuck vertex.
      if (const std::optional<Point_2> p = point_in_star_kernel(ring)) {
        if (valid && *p == uv[v.idx()]) continue;
        uv[v.idx()] = *p;
        ++moves_this_round;
      }
    }
    report.moves += moves_this_round;
    bad = non_positive_faces(mesh, uv);
    if (moves_this_round == 0) {
      if (rings == max_extra_rings) break;  // nothing within reach can move
      ++rings;
    }
  }
  report.remaining_non_positive = bad.size();
  if (!bad.empty()) report.first_remaining = bad.front();
  return report;
}

}  // namespace ism
