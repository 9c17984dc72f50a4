// Refinement never removes an element, so refined indices stay dense and the indices a
// traced path refers to stay valid for every face the insertion does not touch.
#include "algorithms/partition/refined_mesh.h"

#include <CGAL/boost/graph/Euler_operations.h>

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

#include "kernel/face_barycentric.h"
#include "kernel/predicates.h"

namespace ism {

RefinedMesh make_refined_mesh(const Mesh& original) {
  RefinedMesh r;
  r.mesh = original;
  for (Vertex_index v : original.vertices()) r.place.push_back(SurfacePoint::on_vertex(v));
  for (Face_index f : original.faces()) r.face_original.push_back(f.idx());
  r.face_stamp.assign(original.number_of_faces(), 0);
  return r;
}

namespace {

// Exact parameter of a point along original halfedge h, when the point lies on h's edge.
std::optional<Exact_rational> param_on(const SurfacePoint& p, Halfedge_index h, const Mesh& m) {
  if (const auto* v = std::get_if<SurfacePoint::OnVertex>(&p.where)) {
    if (v->vertex == m.source(h)) return Exact_rational(0);
    if (v->vertex == m.target(h)) return Exact_rational(1);
    return std::nullopt;
  }
  if (const auto* e = std::get_if<SurfacePoint::OnEdge>(&p.where)) {
    if (e->halfedge == h) return Exact_rational(e->t);
    if (e->halfedge == m.opposite(h)) return Exact_rational(1) - e->t;
  }
  return std::nullopt;
}

// An original halfedge whose edge carries both points, if any.
std::optional<Halfedge_index> common_edge(const SurfacePoint& a, const SurfacePoint& b, const Mesh& m) {
  std::vector<Halfedge_index> candidates;
  for (const SurfacePoint* p : {&a, &b}) {
    if (const auto* e = std::get_if<SurfacePoint::OnEdge>(&p->where)) candidates.push_back(e->halfedge);
  }
  if (candidates.empty()) {
    const auto* va = std::get_if<SurfacePoint::OnVertex>(&a.where);
    const auto* vb = std::get_if<SurfacePoint::OnVertex>(&b.where);
    if (va == nullptr || vb == nullptr) return std::nullopt;
    const auto [h, found] = CGAL::halfedge(va->vertex, vb->vertex, m);
    if (found) candidates.push_back(h);
  }
  for (Halfedge_index h : candidates) {
    if (param_on(a, h, m) && param_on(b, h, m)) return h;
  }
  return std::nullopt;
}

}  // namespace

// The point is constructed exactly from the two ends' exact barycentric weights and
// rounded once per coordinate, so it is the double place nearest the segment (a point
// on an original edge stays exactly on it). It may still lie half an ulp off the
// segment's line; the inserter therefore checks the faces it creates exactly.
SurfacePoint interpolate_place(const SurfacePoint& a, const SurfacePoint& b, double t, Face_index face_hint,
                               const Mesh& original) {
  const Exact_rational et(t);
  if (const auto h = common_edge(a, b, original)) {
    const Exact_rational ta = *param_on(a, *h, original), tb = *param_on(b, *h, original);
    return SurfacePoint::on_edge(*h, round_to_double(ta + et * (tb - ta)));
  }
  const auto wa = exact_barycentric_in_face(a, face_hint, original);
  const auto wb = exact_barycentric_in_face(b, face_hint, original);
  if (!wa || !wb) throw std::logic_error("interpolate_place: a segment end is not on the face hint");
  std::array<double, 3> w;
  for (int k = 0; k < 3; ++k) w[k] = round_to_double((*wa)[k] + et * ((*wb)[k] - (*wa)[k]));
  return SurfacePoint::in_face(face_hint, w[0], w[1], w[2]);
}

namespace {

struct Inserter {
  RefinedMesh& r;
  const Mesh& original;
  std::uint32_t stamp;
  std::vector<std::uint32_t> region;  // by refined face: the traced face it came from
  std::map<std::uint32_t, std::vector<Face_index>> region_faces;
  std::set<std::uint32_t> fixed_edges;  // recovered segments of this path

  void grow() {
    r.face_original.resize(r.mesh.number_of_faces(), 0);
    r.face_stamp.resize(r.mesh.number_of_faces(), stamp);
    region.resize(r.mesh.number_of_faces(), 0);
  }
  void inherit(Face_index child, Face_index parent) {
    grow();
    r.face_original[child.idx()] = r.face_original[parent.idx()];
    region[child.idx()] = region[parent.idx()];
    r.face_stamp[child.idx()] = stamp;
    r.face_stamp[parent.idx()] = stamp;
    region_faces[region[parent.idx()]].push_back(child);
  }

  std::array<Exact_rational, 3> exact_bary(Vertex_index v, Face_index original_face) const {
    const auto w = exact_barycentric_in_face(r.place[v.idx()], original_face, original);
    if (!w) throw std::logic_error("insert_path: a vertex is not on its face's original face");
    return *w;
  }

  // Whether the refined triangle a, b, c (counterclockwise) is a positively oriented
  // piece of original face `of`, decided exactly on the vertices' places: the condition
  // validation/partition_certificate checks for every refined face.
  bool positive_piece(Vertex_index a, Vertex_index b, Vertex_index c, Face_index of) const {
    return exact_orientation_in_face(exact_bary(a, of), exact_bary(b, of), exact_bary(c, of)) == CGAL::POSITIVE;
  }

  // Whether every face around refined vertex p is a positive piece of its original face.
  bool pieces_positive_around(Vertex_index p) const {
    const Mesh& m = r.mesh;
    for (Halfedge_index h : CGAL::halfedges_around_target(m.halfedge(p), m)) {
      const Face_index f = m.face(h);
      if (f == Face_index()) continue;
      if (!positive_piece(m.source(h), p, m.target(m.next(h)), Face_index(r.face_original[f.idx()]))) return false;
    }
    return true;
  }

  // Splits the edge of halfedge h (u -> w) at the given place; cuts its faces to their
  // opposite corners. Returns the new vertex and the halfedge new -> w.
  Vertex_index split(Halfedge_index h, const SurfacePoint& place) {
    Mesh& m = r.mesh;
    const Face_index f1 = m.face(h), f2 = m.face(m.opposite(h));
    const Halfedge_index hnew = CGAL::Euler::split_edge(h, m);  // u -> p, then h: p -> w
    const Vertex_index p = m.target(hnew);
    m.point(p) = position_3(place, original);
    r.place.resize(m.number_of_vertices());
    r.place[p.idx()] = place;
    if (f1 != Face_index()) {
      const Halfedge_index cut = CGAL::Euler::split_face(hnew, m.next(h), m);
      inherit(m.face(m.opposite(cut)), f1);
      inherit(m.face(cut), f1);
    }
    if (f2 != Face_index()) {
      const Halfedge_index ho = m.opposite(h);  // w -> p
      const Halfedge_index cut = CGAL::Euler::split_face(ho, m.next(m.opposite(hnew)), m);
      inherit(m.face(m.opposite(cut)), f2);
      inherit(m.face(cut), f2);
    }
    return p;
  }

  Point_3 bary(Vertex_index v, Face_index original_face) const {
    const auto w = barycentric_in_face(r.place[v.idx()], original_face, original);
    if (!w) throw std::logic_error("insert_path: a vertex is not on its face's original face");
    return *w;
  }

  // Sloan's recovery of edge u-v inside the pieces of one traced face.
  bool recover(Vertex_index u, Vertex_index v, std::uint32_t reg) {
    Mesh& m = r.mesh;
    const Face_index of(r.face_original[reg]);
    const Point_3 pu = bary(u, of), pv = bary(v, of);
    for (int round = 0; round < 1000; ++round) {
      if (CGAL::halfedge(u, v, m).second) return true;
      bool flipped = false;
      for (Face_index f : region_faces[reg]) {
        for (Halfedge_index h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
          const Face_index g = m.face(m.opposite(h));
          if (g == Face_index() || region[g.idx()] != reg || fixed_edges.count(m.edge(h).idx())) continue;
          const Vertex_index a = m.source(h), b = m.target(h);
          const Vertex_index c = m.target(m.next(h)), d = m.target(m.next(m.opposite(h)));
          const Point_3 pa = bary(a, of), pb = bary(b, of);
          const auto sa = orientation_3_origin(pu, pv, pa), sb = orientation_3_origin(pu, pv, pb);
          const auto su = orientation_3_origin(pa, pb, pu), sv = orientation_3_origin(pa, pb, pv);
          const bool crosses = static_cast<int>(sa) * static_cast<int>(sb) < 0 &&
                               static_cast<int>(su) * static_cast<int>(sv) < 0;
          if (!crosses) continue;
          // The flip replaces a, b, c and b, a, d by a, d, c and d, b, c; it is taken only
          // when both are positive pieces (the quad is strictly convex), decided exactly.
          if (!positive_piece(a, d, c, of) || !positive_piece(d, b, c, of)) continue;
          CGAL::Euler::flip_edge(h, m);
          r.face_stamp[f.idx()] = stamp;
          r.face_stamp[g.idx()] = stamp;
          flipped = true;
          break;
        }
        if (flipped) break;
      }
      if (!flipped) return false;
    }
    return false;
  }
};

}  // namespace

InsertedPath insert_path(RefinedMesh& r, const Mesh& original, const TracedPath& path, std::uint32_t stamp) {
  InsertedPath out;
  Mesh& m = r.mesh;
  Inserter ins{r, original, stamp, {}, {}, {}};
  ins.region.resize(m.number_of_faces());
  for (Face_index f : m.faces()) ins.region[f.idx()] = f.idx();
  for (Face_index f : path.faces) {
    if (f != Face_index()) ins.region_faces[f.idx()] = {f};
  }
  // Steiner points grouped by edge, ordered along halfedge(edge) by their exact
  // parameter there (1 - t of a point given on the opposite halfedge is exact here; in
  // doubles two points could swap, or meet).
  struct EdgePoint {
    Exact_rational along;  // parameter along halfedge(edge)
    double t;              // as given, along the point's own halfedge
    bool reversed;         // given on the opposite halfedge
    std::size_t index;     // in the path
  };
  std::map<std::uint32_t, std::vector<EdgePoint>> on_edge;
  std::vector<Vertex_index> vertex_of(path.points.size());
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    const SurfacePoint& p = path.points[i];
    if (const auto* v = std::get_if<SurfacePoint::OnVertex>(&p.where)) {
      vertex_of[i] = v->vertex;
    } else if (const auto* e = std::get_if<SurfacePoint::OnEdge>(&p.where)) {
      const Edge_index ed = m.edge(e->halfedge);
      const bool reversed = m.halfedge(ed) != e->halfedge;
      on_edge[ed.idx()].push_back({reversed ? Exact_rational(1) - e->t : Exact_rational(e->t), e->t, reversed, i});
    } else {
      out.failure = "a path point inside a face";
      return out;
    }
  }
  for (auto& [edge, points] : on_edge) {
    std::sort(points.begin(), points.end(), [](const EdgePoint& x, const EdgePoint& y) {
      return x.along < y.along || (x.along == y.along && x.index < y.index);
    });
    Halfedge_index h = m.halfedge(Edge_index(edge));
    const SurfacePoint pu = r.place[m.source(h).idx()], pw = r.place[m.target(h).idx()];
    Face_index hint = m.face(h) != Face_index() ? m.face(h) : m.face(m.opposite(h));
    const Face_index original_hint(r.face_original[hint.idx()]);
    for (const EdgePoint& point : points) {
      const std::size_t index = point.index;
      // Interpolated from the end the point's own parameter starts at, so that its
      // given double is used as it is.
      const SurfacePoint place = point.reversed ? interpolate_place(pw, pu, point.t, original_hint, original)
                                                : interpolate_place(pu, pw, point.t, original_hint, original);
      vertex_of[index] = ins.split(h, place);
      // The rounded split point may lie off the edge's line, or out of order along it:
      // then a face around it folds, and the path is refused rather than inserted.
      if (!ins.pieces_positive_around(vertex_of[index])) {
        out.failure = "path point " + std::to_string(index) + " rounds to a place that folds a face of its edge";
        return out;
      }
      // h now runs from the new vertex to w: the next point is further along it.
    }
  }
  out.vertices = vertex_of;
  for (std::size_t i = 0; i + 1 < vertex_of.size(); ++i) {
    const Vertex_index u = vertex_of[i], v = vertex_of[i + 1];
    if (u == v) {
      out.failure = "a zero-length segment";
      return out;
    }
    if (!CGAL::halfedge(u, v, m).second) {
      if (path.faces[i] == Face_index() || !ins.recover(u, v, path.faces[i].idx())) {
        out.failure = "segment " + std::to_string(i) + " cannot be made an edge (the path crosses itself?)";
        return out;
      }
    }
    const Halfedge_index h = CGAL::halfedge(u, v, m).first;
    ins.fixed_edges.insert(m.edge(h).idx());
    out.halfedges.push_back(h);
  }
  ins.grow();
  // Euler splits may leave a boundary vertex pointing at an inner halfedge; rotations
  // (outgoing_halfedges_ccw) start at the border.
  m.set_vertex_halfedge_to_border_halfedge();
  out.ok = true;
  return out;
}

}  // namespace ism
