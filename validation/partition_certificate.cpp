// Every check reads the refined halfedge structure and the stored lists; the only
// geometric test is the sign of one 3x3 determinant per refined face, evaluated exactly.
#include "validation/partition_certificate.h"

#include <algorithm>
#include <map>
#include <set>

#include "kernel/predicates.h"

namespace ism {
namespace {

using Q = Exact_rational;

// Exact barycentric coordinates (summing to 1) of a place in closed face f, or nothing
// when it is not on f: a vertex is a unit vector, an edge point at t is (1 - t, t) on
// its corners, a face point's weights divided by their sum, all in rationals.
std::optional<std::array<Q, 3>> exact_barycentric(const SurfacePoint& p, Face_index f, const Mesh& mesh) {
  const std::array<Vertex_index, 3> c = face_corners(f, mesh);
  const auto corner = [&c](Vertex_index v) {
    for (int i = 0; i < 3; ++i)
      if (c[i] == v) return i;
    return -1;
  };
  std::array<Q, 3> w{Q(0), Q(0), Q(0)};
  if (const auto* v = std::get_if<SurfacePoint::OnVertex>(&p.where)) {
    const int i = corner(v->vertex);
    if (i < 0) return std::nullopt;
    w[i] = 1;
  } else if (const auto* e = std::get_if<SurfacePoint::OnEdge>(&p.where)) {
    const int i = corner(mesh.source(e->halfedge)), j = corner(mesh.target(e->halfedge));
    if (i < 0 || j < 0) return std::nullopt;
    w[i] = Q(1) - Q(e->t);
    w[j] = Q(e->t);
  } else {
    const auto& in = std::get<SurfacePoint::InFace>(p.where);
    if (in.face != f) return std::nullopt;
    const Q sum = Q(in.weights[0]) + Q(in.weights[1]) + Q(in.weights[2]);
    if (CGAL::sign(sum) != CGAL::POSITIVE) return std::nullopt;
    for (int k = 0; k < 3; ++k) w[k] = Q(in.weights[k]) / sum;
  }
  return w;
}

struct Checker {
  const MeshPartition& p;
  const Mesh* original[2];
  PartitionCertificate c;
  std::vector<int> edge_path[2];

  bool fail(const std::string& check, int side, long long index, const std::string& what) {
    if (c.failed_check.empty()) {
      c.failed_check = check;
      c.failure_side = side;
      c.failure_index = index;
      c.failure = check + ": " + std::string(side == 0 ? "A" : "B") + " " + what + " (index " + std::to_string(index) + ")";
    }
    return false;
  }

  bool refinement(int s) {
    const PartitionSide& ps = p.side[s];
    const Mesh& m = ps.refined;
    if (ps.vertex_on_original.size() != m.number_of_vertices() || ps.face_original.size() != m.number_of_faces()) {
      return fail("refinement", s, -1, "per-element arrays do not match the refined mesh");
    }
    for (Face_index f : m.faces()) {
      ++c.faces_checked;
      const std::uint32_t of = ps.face_original[f.idx()];
      if (of >= original[s]->number_of_faces()) return fail("refinement", s, f.idx(), "face has no original face");
      const auto v = face_corners(f, m);
      const std::optional<Orientation> o = refined_face_orientation(
          {ps.vertex_on_original[v[0].idx()], ps.vertex_on_original[v[1].idx()], ps.vertex_on_original[v[2].idx()]},
          Face_index(of), *original[s]);
      if (!o) return fail("refinement", s, f.idx(), "face has a corner outside its original face");
      if (*o != Orientation::positive) {
        ++c.negative_faces;
        return fail("refinement", s, f.idx(), "face is not positively oriented inside its original face");
      }
    }
    return true;
  }

  bool paths(int s) {
    const PartitionSide& ps = p.side[s];
    const Mesh& m = ps.refined;
    if (ps.path_vertices.size() != p.paths.size() || ps.feature_vertex.size() != p.features) {
      return fail("path_endpoints", s, -1, "path or feature lists have the wrong length");
    }
    edge_path[s].assign(m.number_of_edges(), -1);
    std::vector<int> vertex_path(m.number_of_vertices(), -1);
    std::vector<char> is_feature(m.number_of_vertices(), 0);
    for (std::uint32_t v : ps.feature_vertex) is_feature.at(v) = 1;
    for (std::size_t q = 0; q < p.paths.size(); ++q) {
      ++c.paths_checked;
      const auto& vs = ps.path_vertices[q];
      if (vs.size() < 2 || vs.front() != ps.feature_vertex.at(p.paths[q].from) || vs.back() != ps.feature_vertex.at(p.paths[q].to)) {
        return fail("path_endpoints", s, static_cast<long long>(q), "path does not run from its first to its second feature");
      }
      const bool loop = vs.front() == vs.back();
      if (loop && vs.size() < 3) return fail("paths_simple", s, static_cast<long long>(q), "loop path has one edge");
      for (std::size_t k = 0; k + 1 < vs.size(); ++k) {
        const auto [h, found] = CGAL::halfedge(Vertex_index(vs[k]), Vertex_index(vs[k + 1]), m);
        if (!found) return fail("paths_simple", s, static_cast<long long>(q), "path has consecutive vertices without an edge");
        int& owner = edge_path[s][m.edge(h).idx()];
        if (owner == static_cast<int>(q)) return fail("paths_simple", s, static_cast<long long>(q), "path uses an edge twice");
        if (owner >= 0) return fail("paths_disjoint", s, static_cast<long long>(q), "path shares an edge with path " + std::to_string(owner));
        owner = static_cast<int>(q);
      }
      for (std::size_t k = 1; k + 1 < vs.size(); ++k) {
        if (is_feature[vs[k]]) return fail("paths_disjoint", s, static_cast<long long>(q), "path passes through a feature");
        int& owner = vertex_path[vs[k]];
        if (owner == static_cast<int>(q)) return fail("paths_simple", s, static_cast<long long>(q), "path visits a vertex twice");
        if (owner >= 0) return fail("paths_disjoint", s, static_cast<long long>(q), "path shares vertex " + std::to_string(vs[k]) + " with path " + std::to_string(owner));
        owner = static_cast<int>(q);
      }
    }
    return true;
  }

  // (path, end) of a path edge leaving feature vertex v.
  std::pair<int, int> end_of(int s, Halfedge_index h) const {
    const Mesh& m = p.side[s].refined;
    const int q = edge_path[s][m.edge(h).idx()];
    const auto& vs = p.side[s].path_vertices[q];
    const std::uint32_t v = m.source(h).idx(), w = m.target(h).idx();
    if (vs[0] == v && vs[1] == w) return {q, 0};
    return {q, 1};
  }

  std::vector<std::pair<int, int>> rotation(int s, Vertex_index v) const {
    std::vector<std::pair<int, int>> r;
    // Counterclockwise from the border when there is one (whatever halfedge(v) is).
    const Mesh& m = p.side[s].refined;
    Halfedge_index start = m.opposite(m.halfedge(v));
    for (Halfedge_index h : CGAL::halfedges_around_source(v, m)) {
      if (m.is_border(m.opposite(h))) start = h;
    }
    std::vector<Halfedge_index> out;
    Halfedge_index h = start;
    do {
      out.push_back(h);
      if (m.is_border(h)) break;
      h = m.opposite(m.prev(h));
    } while (h != start);
    for (Halfedge_index h : out) {
      if (edge_path[s][p.side[s].refined.edge(h).idx()] >= 0) r.push_back(end_of(s, h));
    }
    return r;
  }

  bool cyclic_order() {
    for (std::size_t f = 0; f < p.features; ++f) {
      ++c.features_checked;
      const auto ra = rotation(0, Vertex_index(p.side[0].feature_vertex[f]));
      auto rb = rotation(1, Vertex_index(p.side[1].feature_vertex[f]));
      bool same = ra.size() == rb.size();
      if (same && !ra.empty()) {
        same = false;
        for (std::size_t k = 0; k < rb.size() && !same; ++k) {
          std::rotate(rb.begin(), rb.begin() + 1, rb.end());
          same = ra == rb;
        }
      }
      if (!same) return fail("cyclic_order", 1, static_cast<long long>(f), "feature has its paths in another cyclic order than on A");
    }
    return true;
  }

  bool patches(int s) {
    const PartitionSide& ps = p.side[s];
    const Mesh& m = ps.refined;
    const std::size_t n = p.patches.size();
    if (ps.face_patch.size() != m.number_of_faces()) return fail("patch_disk", s, -1, "face_patch has the wrong length");
    std::vector<long long> euler(n, 0);
    std::vector<std::size_t> count(n, 0);
    for (Face_index f : m.faces()) {
      const int q = ps.face_patch[f.idx()];
      if (q < 0 || static_cast<std::size_t>(q) >= n) return fail("patch_disk", s, f.idx(), "face belongs to no patch");
      ++euler[q];
      ++count[q];
    }
    std::vector<char> network_vertex(m.number_of_vertices(), 0);
    for (const auto& vs : ps.path_vertices) for (std::uint32_t v : vs) network_vertex[v] = 1;
    for (std::uint32_t v : ps.feature_vertex) network_vertex[v] = 1;
    for (Edge_index e : m.edges()) {
      if (edge_path[s][e.idx()] >= 0) continue;
      const Face_index f = m.face(m.halfedge(e)), g = m.face(m.opposite(m.halfedge(e)));
      if (f == Face_index() || g == Face_index()) return fail("patch_disk", s, e.idx(), "boundary edge is on no path");
      if (ps.face_patch[f.idx()] != ps.face_patch[g.idx()]) return fail("patch_disk", s, ps.face_patch[f.idx()], "patch meets another across a non-path edge");
      --euler[ps.face_patch[f.idx()]];
    }
    for (Vertex_index v : m.vertices()) {
      if (network_vertex[v.idx()]) continue;
      ++euler[ps.face_patch[m.face(m.halfedge(v)).idx()]];
    }
    // Connectivity by flood fill across non-path edges.
    std::vector<char> seen(m.number_of_faces(), 0);
    std::vector<std::size_t> components(n, 0);
    for (Face_index f0 : m.faces()) {
      if (seen[f0.idx()]) continue;
      ++components[ps.face_patch[f0.idx()]];
      std::vector<Face_index> stack{f0};
      seen[f0.idx()] = 1;
      while (!stack.empty()) {
        const Face_index f = stack.back();
        stack.pop_back();
        for (Halfedge_index h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
          const Face_index g = m.face(m.opposite(h));
          if (edge_path[s][m.edge(h).idx()] >= 0 || g == Face_index() || seen[g.idx()]) continue;
          seen[g.idx()] = 1;
          stack.push_back(g);
        }
      }
    }
    for (std::size_t q = 0; q < n; ++q) {
      ++c.patches_checked;
      if (components[q] != 1 || euler[q] != 1) {
        return fail("patch_disk", s, static_cast<long long>(q), "patch is not a disk (" + std::to_string(components[q]) +
                                                                  " components, Euler characteristic " + std::to_string(euler[q]) + ")");
      }
    }
    // Boundary walks.
    std::set<std::pair<std::uint32_t, bool>> used;
    for (std::size_t q = 0; q < n; ++q) {
      const auto& sides = p.patches[q].sides;
      if (sides.empty()) return fail("patch_sides", s, static_cast<long long>(q), "patch has no sides");
      for (std::size_t k = 0; k < sides.size(); ++k) {
        const PatchSide& x = sides[k];
        if (x.path >= p.paths.size()) return fail("patch_sides", s, static_cast<long long>(q), "patch names a missing path");
        if (!used.insert({x.path, x.reversed}).second) return fail("patch_sides", s, static_cast<long long>(q), "a path side bounds two patches");
        const auto& vs = ps.path_vertices[x.path];
        const std::uint32_t a = x.reversed ? vs[vs.size() - 1] : vs[0], b = x.reversed ? vs[vs.size() - 2] : vs[1];
        const std::uint32_t y = x.reversed ? vs[1] : vs[vs.size() - 2], z = x.reversed ? vs[0] : vs[vs.size() - 1];
        const Halfedge_index first = CGAL::halfedge(Vertex_index(a), Vertex_index(b), m).first;
        const Halfedge_index last = CGAL::halfedge(Vertex_index(y), Vertex_index(z), m).first;
        if (m.face(first) == Face_index() || ps.face_patch[m.face(first).idx()] != static_cast<int>(q)) {
          return fail("patch_sides", s, static_cast<long long>(q), "side " + std::to_string(k) + " does not bound the patch");
        }
        Halfedge_index h = m.next(last);
        while (edge_path[s][m.edge(h).idx()] < 0) h = m.next(m.opposite(h));
        const auto [np, ne] = end_of(s, h);
        const PatchSide& want = sides[(k + 1) % sides.size()];
        if (static_cast<std::uint32_t>(np) != want.path || (ne == 1) != want.reversed) {
          return fail("patch_sides", s, static_cast<long long>(q), "boundary walk leaves side " + std::to_string(k) + " to another side than listed");
        }
      }
    }
    for (std::size_t q = 0; q < p.paths.size(); ++q) {
      const auto& vs = ps.path_vertices[q];
      for (bool reversed : {false, true}) {
        const std::uint32_t a = reversed ? vs[vs.size() - 1] : vs[0], b = reversed ? vs[vs.size() - 2] : vs[1];
        const Halfedge_index h = CGAL::halfedge(Vertex_index(a), Vertex_index(b), m).first;
        if (m.face(h) != Face_index() && !used.count({static_cast<std::uint32_t>(q), reversed})) {
          return fail("patch_sides", s, static_cast<long long>(q), "a side of path bounds no listed patch");
        }
      }
    }
    return true;
  }
};

}  // namespace

std::optional<Orientation> refined_face_orientation(const std::array<SurfacePoint, 3>& corners, Face_index f,
                                                    const Mesh& original) {
  std::array<std::array<Q, 3>, 3> w;
  for (int k = 0; k < 3; ++k) {
    const auto b = exact_barycentric(corners[k], f, original);
    if (!b) return std::nullopt;
    w[k] = *b;
  }
  const Q det = w[0][0] * (w[1][1] * w[2][2] - w[1][2] * w[2][1]) - w[0][1] * (w[1][0] * w[2][2] - w[1][2] * w[2][0]) +
                w[0][2] * (w[1][0] * w[2][1] - w[1][1] * w[2][0]);
  const CGAL::Sign sign = CGAL::sign(det);
  return sign == CGAL::POSITIVE ? Orientation::positive : sign == CGAL::NEGATIVE ? Orientation::negative : Orientation::zero;
}

PartitionCertificate certify_partition(const MeshPartition& partition, const Mesh& original_a, const Mesh& original_b,
                                       bool check_patches) {
  Checker k{partition, {&original_a, &original_b}, {}, {}};
  bool ok = k.refinement(0) && k.refinement(1) && k.paths(0) && k.paths(1) && k.cyclic_order() &&
            (!check_patches || (k.patches(0) && k.patches(1)));
  k.c.legal = ok;
  return k.c;
}

}  // namespace ism
