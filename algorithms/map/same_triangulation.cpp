#include "algorithms/map/same_triangulation.h"

#include <utility>

namespace ism {

std::optional<RegionMatch> match_regions(const Mesh& a, Halfedge_index seed_a, const RegionContinues& continues_a,
                                         const Mesh& b, Halfedge_index seed_b, const RegionContinues& continues_b) {
  RegionMatch out;
  out.vertex_b.assign(a.number_of_vertices(), -1);
  std::vector<long> vertex_a(b.number_of_vertices(), -1);
  std::vector<long> face_b(a.number_of_faces(), -1);
  std::vector<char> face_b_used(b.number_of_faces(), 0);
  const auto match_vertex = [&](Vertex_index va, Vertex_index vb) {
    long& to_b = out.vertex_b[va.idx()];
    long& to_a = vertex_a[vb.idx()];
    if (to_b < 0 && to_a < 0) {
      to_b = static_cast<long>(vb.idx());
      to_a = static_cast<long>(va.idx());
      return true;
    }
    return to_b == static_cast<long>(vb.idx()) && to_a == static_cast<long>(va.idx());
  };
  // Pairs of halfedges whose faces are matched (or about to be): their faces' corners
  // are matched in order, then each side is crossed on both or on neither.
  std::vector<std::pair<Halfedge_index, Halfedge_index>> todo{{seed_a, seed_b}};
  face_b[a.face(seed_a).idx()] = static_cast<long>(b.face(seed_b).idx());
  face_b_used[b.face(seed_b).idx()] = 1;
  while (!todo.empty()) {
    auto [ha, hb] = todo.back();
    todo.pop_back();
    ++out.faces;
    for (int k = 0; k < 3; ++k, ha = a.next(ha), hb = b.next(hb)) {
      if (!match_vertex(a.target(ha), b.target(hb))) return std::nullopt;
      const bool on_a = continues_a(ha), on_b = continues_b(hb);
      if (on_a != on_b) return std::nullopt;
      if (!on_a) continue;
      const Halfedge_index oa = a.opposite(ha), ob = b.opposite(hb);
      const Face_index fa = a.face(oa), fb = b.face(ob);
      if (face_b[fa.idx()] >= 0) {
        if (face_b[fa.idx()] != static_cast<long>(fb.idx())) return std::nullopt;
        continue;
      }
      if (face_b_used[fb.idx()]) return std::nullopt;
      face_b[fa.idx()] = static_cast<long>(fb.idx());
      face_b_used[fb.idx()] = 1;
      todo.emplace_back(oa, ob);
    }
  }
  return out;
}

}  // namespace ism
