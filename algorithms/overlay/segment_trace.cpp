#include "algorithms/overlay/segment_trace.h"

#include <algorithm>
#include <array>

#include "kernel/error.h"
#include "kernel/predicates.h"

namespace ism {
namespace {

// The plane: segments, sides by orientation_2, order along the line by the
// coordinate in which the segment moves (x unless it is vertical).
class PlanarGeometry {
 public:
  using Point = Point_2;
  PlanarGeometry(const Point_2& p, const Point_2& q) : p_(p), q_(q) {}
  Orientation side(const Point_2& x) const { return orientation_2(p_, q_, x); }
  static Orientation orient(const Point_2& a, const Point_2& b, const Point_2& c) { return orientation_2(a, b, c); }
  // Negative when a comes before b along the segment's line, zero when they coincide.
  int along(const Point_2& a, const Point_2& b) const {
    const CGAL::Comparison_result forward = CGAL::compare(p_.x(), q_.x());
    if (forward != CGAL::EQUAL) {
      const int c = static_cast<int>(CGAL::compare(a.x(), b.x()));
      return forward == CGAL::SMALLER ? c : -c;
    }
    const int c = static_cast<int>(CGAL::compare(a.y(), b.y()));
    return CGAL::compare(p_.y(), q_.y()) == CGAL::SMALLER ? c : -c;
  }

 private:
  Point_2 p_, q_;
};

// The sphere: minor great arcs through the origin's rays, sides by the sign of
// det[p, q, x], order along the arc's circle by the sign of (a x b) . (p x q), all
// exact (the last in rationals, as it is needed only at vertices on the arc).
class SphereGeometry {
 public:
  using Point = Point_3;
  SphereGeometry(const Point_3& p, const Point_3& q) : p_(p), q_(q), normal_(cross(rational(p), rational(q))) {}
  Orientation side(const Point_3& x) const { return orientation_3_origin(p_, q_, x); }
  static Orientation orient(const Point_3& a, const Point_3& b, const Point_3& c) { return orientation_3_origin(a, b, c); }
  // Negative when a comes before b along the arc's circle (within half a turn).
  int along(const Point_3& a, const Point_3& b) const {
    const std::array<Exact_rational, 3> ab = cross(rational(a), rational(b));
    const Exact_rational d = ab[0] * normal_[0] + ab[1] * normal_[1] + ab[2] * normal_[2];
    return d > 0 ? -1 : (d < 0 ? 1 : 0);
  }

 private:
  static std::array<Exact_rational, 3> rational(const Point_3& p) { return {p.x(), p.y(), p.z()}; }
  static std::array<Exact_rational, 3> cross(const std::array<Exact_rational, 3>& a, const std::array<Exact_rational, 3>& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  }
  Point_3 p_, q_;
  std::array<Exact_rational, 3> normal_;
};

template <class Geometry>
class Walker {
 public:
  using Point = typename Geometry::Point;
  Walker(const Mesh& mesh, const std::vector<Point>& uv, const Point& p, const Point& q, TraceBuffers& out,
         const std::optional<MeshElement>& end)
      : mesh_(mesh), uv_(uv), q_(q), geometry_(p, q), out_(out) {
    if (end && end->kind == MeshElement::Kind::face) end_face_ = end->index;
  }

  MeshElement run(MeshElement place) {
    // Each step strictly advances along the segment or moves from a vertex or edge
    // into a face: a valid triangulation is left after a bounded number of steps.
    const std::size_t limit = 4 * (mesh_.number_of_faces() + mesh_.number_of_vertices()) + 8;
    for (std::size_t step = 0; step < limit; ++step) {
      bool done = false;
      switch (place.kind) {
        case MeshElement::Kind::face: done = leave_face(place); break;
        case MeshElement::Kind::vertex: done = leave_vertex(place); break;
        case MeshElement::Kind::edge: done = leave_edge(place); break;
      }
      if (done) return end_;
    }
    throw PreconditionError("trace_segment: the walk does not terminate (is the embedding valid?)");
  }

 private:
  Orientation side(Vertex_index v) const { return geometry_.side(uv_[v.idx()]); }
  int along(const Point& a, const Point& b) const { return geometry_.along(a, b); }
  const Point& at(Vertex_index v) const { return uv_[v.idx()]; }

  void add_piece(MeshElement::Kind kind, std::uint32_t index) { out_.pieces.push_back({kind, index}); }
  void add_station(MeshElement::Kind kind, std::uint32_t index) { out_.stations.push_back({kind, index}); }

  Face_index face_beyond(Halfedge_index h) const {
    const Halfedge_index o = mesh_.opposite(h);
    if (mesh_.is_border(o)) throw PreconditionError("trace_segment: the segment leaves the triangulated domain");
    return mesh_.face(o);
  }

  // In the open face: find where the line leaves it (an edge from the segment's right
  // to its left side, or a vertex on the line that is not the entry).
  bool leave_face(MeshElement& place) {
    const Face_index f(place.index);
    add_piece(MeshElement::Kind::face, place.index);
    if (place.index == end_face_) return end_at(place);  // q is inside: the segment ends here
    if (entry_ != Halfedge_index()) return leave_entered_face(f, place);
    const Halfedge_index first = mesh_.halfedge(f);
    std::array<Halfedge_index, 3> h{first, mesh_.next(first), mesh_.next(mesh_.next(first))};
    std::array<Orientation, 3> s{};  // side of the source of h[k]
    for (int k = 0; k < 3; ++k) s[k] = side(mesh_.source(h[k]));
    for (int k = 0; k < 3; ++k) {
      const int n = (k + 1) % 3;
      // The vertex c = source(h[n]) is on the line. The edge opposite c is h[k+2], from
      // c's successor (side s[k+2]) to its predecessor (side s[k]); when that edge runs
      // from the right to the left side it is the exit, and c was the entry.
      if (s[n] == Orientation::zero) {
        if (s[(k + 2) % 3] == Orientation::negative && s[k] == Orientation::positive) continue;  // entry vertex
        return reach_vertex(mesh_.source(h[n]), {MeshElement::Kind::face, f.idx()}, place);
      }
    }
    for (int k = 0; k < 3; ++k) {
      const int n = (k + 1) % 3;
      if (s[k] == Orientation::negative && s[n] == Orientation::positive) return leave_through(h[k], f, place);
    }
    throw PreconditionError("trace_segment: no exit from face " + std::to_string(f.idx()) + " (is the embedding valid?)");
  }

  // The face was entered across the interior of entry_, which runs from the segment's
  // left side (its source) to its right (its target), so only the third corner's side
  // is unknown: on the line it is where the segment goes; otherwise the exit is the
  // edge from the right side to the left one (halving the side tests of a walk, most
  // of whose steps are these).
  bool leave_entered_face(Face_index f, MeshElement& place) {
    const Halfedge_index into = mesh_.next(entry_), back = mesh_.next(into);
    entry_ = Halfedge_index();
    const Vertex_index w = mesh_.target(into);
    switch (side(w)) {
      case Orientation::zero: return reach_vertex(w, {MeshElement::Kind::face, f.idx()}, place);
      case Orientation::positive: return leave_through(into, f, place);
      case Orientation::negative: return leave_through(back, f, place);
    }
    return false;
  }

  // Leaves face f through the interior of its halfedge h (from the right side to the
  // left), unless q comes first: in f, or on h.
  bool leave_through(Halfedge_index h, Face_index f, MeshElement& place) {
    if (end_face_ == none_) {  // else q is inside another face: neither in f nor on h
      const Orientation q_side = Geometry::orient(at(mesh_.source(h)), at(mesh_.target(h)), q_);
      if (q_side == Orientation::positive) return end_at({MeshElement::Kind::face, f.idx()});
      if (q_side == Orientation::zero) return end_at({MeshElement::Kind::edge, h.idx()});
    }
    add_station(MeshElement::Kind::edge, h.idx());
    place = {MeshElement::Kind::face, face_beyond(h).idx()};
    entry_ = mesh_.opposite(h);
    return false;
  }

  // At a vertex on the segment: continue along an edge that points forward, or into
  // the face whose wedge holds the direction (its first side right, its second left).
  bool leave_vertex(MeshElement& place) {
    const Vertex_index v(place.index);
    const std::vector<Halfedge_index> out = outgoing_halfedges_ccw(mesh_, v);
    for (Halfedge_index h : out) {
      const Vertex_index w = mesh_.target(h);
      if (side(w) != Orientation::zero) continue;
      if (along(at(v), at(w)) >= 0) continue;  // behind
      return along_edge_to_target(h, place);
    }
    for (std::size_t k = 0; k < out.size(); ++k) {
      const Halfedge_index h = out[k];
      if (mesh_.is_border(h)) continue;  // no face on its left
      const Vertex_index a = mesh_.target(h), b = mesh_.target(out[(k + 1) % out.size()]);
      if (side(a) == Orientation::negative && side(b) == Orientation::positive) {
        place = {MeshElement::Kind::face, mesh_.face(h).idx()};
        return false;
      }
    }
    throw PreconditionError("trace_segment: the segment leaves the domain at vertex " + std::to_string(v.idx()));
  }

  // Inside an edge (only where the segment starts): along it, or into a side face.
  bool leave_edge(MeshElement& place) {
    const Halfedge_index h(place.index);
    const Vertex_index a = mesh_.source(h), b = mesh_.target(h);
    if (side(a) == Orientation::zero && side(b) == Orientation::zero) {
      return along_edge_to_target((along(at(a), at(b)) < 0) ? h : mesh_.opposite(h), place);
    }
    const Orientation q_side = Geometry::orient(at(a), at(b), q_);
    const Halfedge_index towards = (q_side == Orientation::positive) ? h : mesh_.opposite(h);
    if (mesh_.is_border(towards)) throw PreconditionError("trace_segment: the segment leaves the triangulated domain");
    place = {MeshElement::Kind::face, mesh_.face(towards).idx()};
    return false;
  }

  // Moves along halfedge h to its target w, which lies ahead on the segment's line:
  // the segment ends inside the edge, at w, or goes on from w.
  bool along_edge_to_target(Halfedge_index h, MeshElement& place) {
    add_piece(MeshElement::Kind::edge, h.idx());
    return reach_vertex(mesh_.target(h), {MeshElement::Kind::edge, h.idx()}, place);
  }

  // Vertex c lies ahead on the segment's line: the segment ends in `before` (when q
  // comes first), at c, or passes c and goes on from it.
  bool reach_vertex(Vertex_index c, const MeshElement& before, MeshElement& place) {
    const int compare = along(at(c), q_);
    if (compare > 0) return end_at(before);
    if (compare == 0) return end_at({MeshElement::Kind::vertex, c.idx()});
    add_station(MeshElement::Kind::vertex, c.idx());
    place = {MeshElement::Kind::vertex, c.idx()};
    return false;
  }

  bool end_at(const MeshElement& place) {
    end_ = place;
    return true;
  }

  const Mesh& mesh_;
  const std::vector<Point>& uv_;
  const Point q_;
  Geometry geometry_;
  TraceBuffers& out_;
  MeshElement end_;
  Halfedge_index entry_;  // the halfedge of the current face the walk came in by, if it did
  static constexpr std::uint32_t none_ = UINT32_MAX;
  std::uint32_t end_face_ = none_;  // the face that holds q, when known
};

}  // namespace

MeshElement trace_segment(const Mesh& mesh, const std::vector<Point_2>& uv, const Point_2& p, const Point_2& q,
                          const MeshElement& start, TraceBuffers& out, std::optional<MeshElement> end) {
  if (p == q) throw PreconditionError("trace_segment: the segment has zero length");
  return Walker<PlanarGeometry>(mesh, uv, p, q, out, end).run(start);
}

MeshElement trace_arc(const Mesh& mesh, const std::vector<Point_3>& xyz, const Point_3& p, const Point_3& q,
                      const MeshElement& start, TraceBuffers& out, std::optional<MeshElement> end) {
  if (CGAL::collinear(Point_3(CGAL::ORIGIN), p, q)) {
    throw PreconditionError("trace_arc: the endpoints are on one line through the centre (no unique minor arc)");
  }
  return Walker<SphereGeometry>(mesh, xyz, p, q, out, end).run(start);
}

MeshElement locate_on_sphere_by_scan(const Mesh& mesh, const std::vector<Point_3>& xyz, const Point_3& p) {
  const auto same_ray = [&](const Point_3& a) {
    return a == p || (CGAL::collinear(Point_3(CGAL::ORIGIN), a, p) && CGAL::angle(a, Point_3(CGAL::ORIGIN), p) == CGAL::ACUTE);
  };
  for (Vertex_index v : mesh.vertices()) {
    if (same_ray(xyz[v.idx()])) return {MeshElement::Kind::vertex, v.idx()};
  }
  for (Face_index f : mesh.faces()) {
    const auto c = face_corners(f, mesh);
    std::array<Orientation, 3> s{};
    for (int k = 0; k < 3; ++k) s[k] = orientation_3_origin(xyz[c[k].idx()], xyz[c[(k + 1) % 3].idx()], p);
    const int zeros = (s[0] == Orientation::zero) + (s[1] == Orientation::zero) + (s[2] == Orientation::zero);
    const bool no_negative = s[0] != Orientation::negative && s[1] != Orientation::negative && s[2] != Orientation::negative;
    if (!no_negative) continue;
    if (zeros == 0) return {MeshElement::Kind::face, f.idx()};
    if (zeros == 1) {  // inside the arc whose plane holds p
      for (int k = 0; k < 3; ++k) {
        if (s[k] == Orientation::zero)
          return {MeshElement::Kind::edge, CGAL::halfedge(c[k], c[(k + 1) % 3], mesh).first.idx()};
      }
    }
  }
  throw PreconditionError("locate_on_sphere_by_scan: no face holds the point (is the embedding valid?)");
}

MeshElement locate_by_walk(const Mesh& mesh, const std::vector<Point_2>& uv, const Point_2& p) {
  const auto vertices = mesh.vertices();
  const auto from = std::find_if(vertices.begin(), vertices.end(), [&](Vertex_index v) { return !mesh.is_isolated(v); });
  if (from == vertices.end()) return locate_by_scan(mesh, uv, p);  // no face: the scan's error
  const Vertex_index v = *from;
  if (uv[v.idx()] == p) return {MeshElement::Kind::vertex, v.idx()};
  TraceBuffers unused;
  MeshElement place;
  try {
    place = Walker<PlanarGeometry>(mesh, uv, uv[v.idx()], p, unused, std::nullopt).run({MeshElement::Kind::vertex, v.idx()});
  } catch (const PreconditionError&) {
    return locate_by_scan(mesh, uv, p);  // the walk left the domain, which is not convex there
  }
  // The scan's name for an edge (a place is unique, but an edge has two halfedges): the
  // edge's first one. Surface_mesh's edge(h) remembers h, so halfedge(edge(h)) would be
  // h again; the edge's index forgets it.
  if (place.kind == MeshElement::Kind::edge) {
    place.index = mesh.halfedge(Edge_index(mesh.edge(Halfedge_index(place.index)).idx())).idx();
  }
  return place;
}

MeshElement locate_by_scan(const Mesh& mesh, const std::vector<Point_2>& uv, const Point_2& p) {
  for (Vertex_index v : mesh.vertices()) {
    if (uv[v.idx()] == p) return {MeshElement::Kind::vertex, v.idx()};
  }
  for (Edge_index e : mesh.edges()) {
    const Halfedge_index h = mesh.halfedge(e);
    const Point_2& a = uv[mesh.source(h).idx()];
    const Point_2& b = uv[mesh.target(h).idx()];
    if (orientation_2(a, b, p) == Orientation::zero && CGAL::collinear_are_strictly_ordered_along_line(a, p, b)) {
      return {MeshElement::Kind::edge, h.idx()};
    }
  }
  for (Face_index f : mesh.faces()) {
    const auto c = face_corners(f, mesh);
    if (orientation_2(uv[c[0].idx()], uv[c[1].idx()], p) == Orientation::positive &&
        orientation_2(uv[c[1].idx()], uv[c[2].idx()], p) == Orientation::positive &&
        orientation_2(uv[c[2].idx()], uv[c[0].idx()], p) == Orientation::positive) {
      return {MeshElement::Kind::face, f.idx()};
    }
  }
  throw PreconditionError("locate_by_scan: the point lies outside the triangulation");
}

}  // namespace ism
