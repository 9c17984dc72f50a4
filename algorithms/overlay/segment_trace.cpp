#include "algorithms/overlay/segment_trace.h"

#include <array>

#include "kernel/error.h"
#include "kernel/predicates.h"

namespace ism {
namespace {

class Walker {
 public:
  Walker(const Mesh& mesh, const std::vector<Point_2>& uv, const Point_2& p, const Point_2& q, TraceBuffers& out)
      : mesh_(mesh), uv_(uv), p_(p), q_(q), out_(out) {}

  Place run(Place place) {
    // Each step strictly advances along the segment or moves from a vertex or edge
    // into a face: a valid triangulation is left after a bounded number of steps.
    const std::size_t limit = 4 * (mesh_.number_of_faces() + mesh_.number_of_vertices()) + 8;
    for (std::size_t step = 0; step < limit; ++step) {
      bool done = false;
      switch (place.kind) {
        case Place::Kind::face: done = leave_face(place); break;
        case Place::Kind::vertex: done = leave_vertex(place); break;
        case Place::Kind::edge: done = leave_edge(place); break;
      }
      if (done) return end_;
    }
    throw PreconditionError("trace_segment: the walk does not terminate (is the embedding valid?)");
  }

 private:
  Orientation side(Vertex_index v) const { return orientation_2(p_, q_, uv_[v.idx()]); }

  // Order along the segment of two points on its line, exactly: along the line the
  // order is that of the coordinate in which the segment moves (x unless vertical).
  // Negative when a comes before b, zero when they coincide.
  int along(const Point_2& a, const Point_2& b) const {
    const CGAL::Comparison_result forward = CGAL::compare(p_.x(), q_.x());
    if (forward != CGAL::EQUAL) {
      const int c = static_cast<int>(CGAL::compare(a.x(), b.x()));
      return forward == CGAL::SMALLER ? c : -c;
    }
    const int c = static_cast<int>(CGAL::compare(a.y(), b.y()));
    return CGAL::compare(p_.y(), q_.y()) == CGAL::SMALLER ? c : -c;
  }
  const Point_2& at(Vertex_index v) const { return uv_[v.idx()]; }

  void add_piece(Place::Kind kind, std::uint32_t index) { out_.pieces.push_back({kind, index}); }
  void add_station(Place::Kind kind, std::uint32_t index) { out_.stations.push_back({kind, index}); }

  Face_index face_beyond(Halfedge_index h) const {
    const Halfedge_index o = mesh_.opposite(h);
    if (mesh_.is_border(o)) throw PreconditionError("trace_segment: the segment leaves the triangulated domain");
    return mesh_.face(o);
  }

  // In the open face: find where the line leaves it (an edge from the segment's right
  // to its left side, or a vertex on the line that is not the entry).
  bool leave_face(Place& place) {
    const Face_index f(place.index);
    add_piece(Place::Kind::face, place.index);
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
        const Vertex_index c = mesh_.source(h[n]);
        const int compare = along(at(c), q_);
        if (compare > 0) return end_at({Place::Kind::face, f.idx()});
        if (compare == 0) return end_at({Place::Kind::vertex, c.idx()});
        add_station(Place::Kind::vertex, c.idx());
        place = {Place::Kind::vertex, c.idx()};
        return false;
      }
    }
    for (int k = 0; k < 3; ++k) {
      const int n = (k + 1) % 3;
      if (s[k] == Orientation::negative && s[n] == Orientation::positive) {  // exit edge h[k]
        const Orientation q_side = orientation_2(uv_[mesh_.source(h[k]).idx()], uv_[mesh_.target(h[k]).idx()], q_);
        if (q_side == Orientation::positive) return end_at({Place::Kind::face, f.idx()});
        if (q_side == Orientation::zero) return end_at({Place::Kind::edge, h[k].idx()});
        add_station(Place::Kind::edge, h[k].idx());
        place = {Place::Kind::face, face_beyond(h[k]).idx()};
        return false;
      }
    }
    throw PreconditionError("trace_segment: no exit from face " + std::to_string(f.idx()) + " (is the embedding valid?)");
  }

  // At a vertex on the segment: continue along an edge that points forward, or into
  // the face whose wedge holds the direction (its first side right, its second left).
  bool leave_vertex(Place& place) {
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
        place = {Place::Kind::face, mesh_.face(h).idx()};
        return false;
      }
    }
    throw PreconditionError("trace_segment: the segment leaves the domain at vertex " + std::to_string(v.idx()));
  }

  // Inside an edge (only where the segment starts): along it, or into a side face.
  bool leave_edge(Place& place) {
    const Halfedge_index h(place.index);
    const Vertex_index a = mesh_.source(h), b = mesh_.target(h);
    if (side(a) == Orientation::zero && side(b) == Orientation::zero) {
      return along_edge_to_target((along(at(a), at(b)) < 0) ? h : mesh_.opposite(h), place);
    }
    const Orientation q_side = orientation_2(uv_[a.idx()], uv_[b.idx()], q_);
    const Halfedge_index towards = (q_side == Orientation::positive) ? h : mesh_.opposite(h);
    if (mesh_.is_border(towards)) throw PreconditionError("trace_segment: the segment leaves the triangulated domain");
    place = {Place::Kind::face, mesh_.face(towards).idx()};
    return false;
  }

  // Moves along halfedge h to its target w, which lies ahead on the segment's line:
  // the segment ends inside the edge, at w, or goes on from w.
  bool along_edge_to_target(Halfedge_index h, Place& place) {
    const Vertex_index w = mesh_.target(h);
    add_piece(Place::Kind::edge, h.idx());
    const int compare = along(at(w), q_);
    if (compare > 0) return end_at({Place::Kind::edge, h.idx()});
    if (compare == 0) return end_at({Place::Kind::vertex, w.idx()});
    add_station(Place::Kind::vertex, w.idx());
    place = {Place::Kind::vertex, w.idx()};
    return false;
  }

  bool end_at(const Place& place) {
    end_ = place;
    return true;
  }

  const Mesh& mesh_;
  const std::vector<Point_2>& uv_;
  const Point_2 p_, q_;
  TraceBuffers& out_;
  Place end_;
};

}  // namespace

Place trace_segment(const Mesh& mesh, const std::vector<Point_2>& uv, const Point_2& p, const Point_2& q,
                    const Place& start, TraceBuffers& out) {
  if (p == q) throw PreconditionError("trace_segment: the segment has zero length");
  return Walker(mesh, uv, p, q, out).run(start);
}

Place locate_by_scan(const Mesh& mesh, const std::vector<Point_2>& uv, const Point_2& p) {
  for (Vertex_index v : mesh.vertices()) {
    if (uv[v.idx()] == p) return {Place::Kind::vertex, v.idx()};
  }
  for (Edge_index e : mesh.edges()) {
    const Halfedge_index h = mesh.halfedge(e);
    const Point_2& a = uv[mesh.source(h).idx()];
    const Point_2& b = uv[mesh.target(h).idx()];
    if (orientation_2(a, b, p) == Orientation::zero && CGAL::collinear_are_strictly_ordered_along_line(a, p, b)) {
      return {Place::Kind::edge, h.idx()};
    }
  }
  for (Face_index f : mesh.faces()) {
    const auto c = face_corners(f, mesh);
    if (orientation_2(uv[c[0].idx()], uv[c[1].idx()], p) == Orientation::positive &&
        orientation_2(uv[c[1].idx()], uv[c[2].idx()], p) == Orientation::positive &&
        orientation_2(uv[c[2].idx()], uv[c[0].idx()], p) == Orientation::positive) {
      return {Place::Kind::face, f.idx()};
    }
  }
  throw PreconditionError("locate_by_scan: the point lies outside the triangulation");
}

}  // namespace ism
