#include "algorithms/overlay/boundary_merge.h"

#include <algorithm>
#include <map>

#include "kernel/boundary_loops.h"
#include "kernel/error.h"
#include "kernel/predicates.h"
#include "algorithms/parameterization/untangle.h"

namespace ism {
namespace {

// Exact angular order around `centre`: quadrant first, then orientation.
struct AngleLess {
  Point_2 centre;
  bool operator()(const Point_2& p, const Point_2& q) const {
    const int qp = direction_quadrant(centre, p), qq = direction_quadrant(centre, q);
    if (qp != qq) return qp < qq;
    return orientation_2(centre, p, q) == Orientation::positive;
  }
};

struct Refined {
  Mesh mesh;
  std::vector<Point_2> uv;
  std::size_t inserted = 0;
};

// Inserts into `target` every boundary point of `other` lying angularly strictly
// between two consecutive boundary vertices of `target`.
Refined insert_boundary_points(const PlanarEmbedding& target, const PlanarEmbedding& other, const AngleLess& less) {
  const Mesh& m = target.mesh;
  const std::vector<Vertex_index> loop = boundary_loops(m).at(0);
  const std::vector<Vertex_index> other_loop = boundary_loops(other.mesh).at(0);
  std::vector<Point_2> others;
  for (Vertex_index v : other_loop) others.push_back(other.uv[v.idx()]);
  std::sort(others.begin(), others.end(), less);
  // A merged boundary meets each direction from the centre once: a point of the other
  // boundary in the direction of one of ours must be that vertex (decided exactly).
  for (Vertex_index v : loop) {
    const Point_2& p = target.uv[v.idx()];
    const auto [first, last] = std::equal_range(others.begin(), others.end(), p, less);
    for (auto it = first; it != last; ++it)
      if (*it != p)
        throw PreconditionError("merge_boundaries: the other boundary has the point (" + std::to_string(it->x()) + ", " +
                                std::to_string(it->y()) + ") in the direction of boundary vertex " +
                                std::to_string(v.idx()) + " but not at it: the two boundaries cannot be merged");
  }

  Refined out;
  out.uv = target.uv;
  std::vector<Point_3> points;
  for (Vertex_index v : m.vertices()) points.push_back(m.point(v));
  // Per boundary edge (by its face), the points to insert, in angular order.
  std::map<std::uint32_t, std::vector<std::uint32_t>> inserted_in_face;
  std::map<std::uint32_t, std::pair<Vertex_index, Vertex_index>> edge_of_face;
  const auto between = [&](const Point_2& from, const Point_2& to, const Point_2& p) {
    // Strictly between, angularly, going counterclockwise from `from` to `to`.
    const bool wraps = !less(from, to);
    return wraps ? (less(from, p) || less(p, to)) : (less(from, p) && less(p, to));
  };
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const Vertex_index a0 = loop[k], a1 = loop[(k + 1) % loop.size()];
    const Point_2& p0 = target.uv[a0.idx()];
    const Point_2& p1 = target.uv[a1.idx()];
    const Halfedge_index h = CGAL::halfedge(a0, a1, m).first;  // the face side
    std::vector<std::uint32_t> added;
    for (const Point_2& p : others) {
      if (p == p0 || p == p1 || !between(p0, p1, p)) continue;
      // On A's surface: the edge point at the projection parameter onto the chord.
      const Exact_rational dx = Exact_rational(p1.x()) - p0.x(), dy = Exact_rational(p1.y()) - p0.y();
      const Exact_rational t = ((Exact_rational(p.x()) - p0.x()) * dx + (Exact_rational(p.y()) - p0.y()) * dy) / (dx * dx + dy * dy);
      const Point_3& s0 = m.point(a0);
      const Point_3& s1 = m.point(a1);
      points.emplace_back(round_to_double(Exact_rational(s0.x()) + t * (Exact_rational(s1.x()) - s0.x())),
                          round_to_double(Exact_rational(s0.y()) + t * (Exact_rational(s1.y()) - s0.y())),
                          round_to_double(Exact_rational(s0.z()) + t * (Exact_rational(s1.z()) - s0.z())));
      out.uv.push_back(p);
      added.push_back(static_cast<std::uint32_t>(points.size() - 1));
    }
    // `others` is sorted from angle 0; within a wrapping edge, the points after the
    // wrap come first in that order but last along the edge.
    if (!less(p0, p1)) {
      std::stable_partition(added.begin(), added.end(), [&](std::uint32_t i) { return less(p0, out.uv[i]); });
    }
    if (!added.empty()) {
      inserted_in_face[m.face(h).idx()] = added;
      edge_of_face[m.face(h).idx()] = {a0, a1};
      out.inserted += added.size();
    }
  }
  for (const Point_3& p : points) out.mesh.add_vertex(p);
  for (Face_index f : m.faces()) {
    const auto c = face_corners(f, m);
    const auto found = inserted_in_face.find(f.idx());
    if (found == inserted_in_face.end()) {
      out.mesh.add_face(c[0], c[1], c[2]);
      continue;
    }
    const auto [a0, a1] = edge_of_face[f.idx()];
    Vertex_index x = c[0];
    for (Vertex_index v : c) {
      if (v != a0 && v != a1) x = v;
    }
    std::vector<Vertex_index> chain{a0};
    for (std::uint32_t i : found->second) chain.emplace_back(i);
    chain.push_back(a1);
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) out.mesh.add_face(chain[k], chain[k + 1], x);
  }
  return out;
}

}  // namespace

BoundaryMergedPair merge_boundaries(const PlanarEmbedding& a, const PlanarEmbedding& b) {
  const std::vector<Vertex_index> loop = boundary_loops(a.mesh).at(0);
  double cx = 0, cy = 0;
  for (Vertex_index v : loop) {
    cx += a.uv[v.idx()].x();
    cy += a.uv[v.idx()].y();
  }
  const AngleLess less{Point_2(cx / static_cast<double>(loop.size()), cy / static_cast<double>(loop.size()))};
  // Both boundaries must be star-shaped around the centre (each edge sees it on its
  // left), or the angular merge below is not a polygon.
  for (const auto& [e, name] : {std::make_pair(&a, "A"), std::make_pair(&b, "B")}) {
    const std::vector<Vertex_index> l = boundary_loops(e->mesh).at(0);
    for (std::size_t k = 0; k < l.size(); ++k)
      if (orientation_2(e->uv[l[k].idx()], e->uv[l[(k + 1) % l.size()].idx()], less.centre) != Orientation::positive)
        throw PreconditionError(std::string("merge_boundaries: the boundary of ") + name +
                                " is not star-shaped around A's boundary centre");
  }
  Refined ra = insert_boundary_points(a, b, less);
  Refined rb = insert_boundary_points(b, a, less);
  for (const auto& [refined, name] : {std::make_pair(&ra, "A"), std::make_pair(&rb, "B")}) {
    const std::vector<Face_index> bad = non_positive_faces(refined->mesh, refined->uv);
    if (!bad.empty()) {
      throw PreconditionError(std::string("merge_boundaries: inserting the other boundary's points into ") + name +
                              " flips face " + std::to_string(bad.front().idx()) + " (a point lies too far inside a chord)");
    }
  }
  return {std::move(ra.mesh), std::move(rb.mesh), std::move(ra.uv), std::move(rb.uv), ra.inserted, rb.inserted};
}

}  // namespace ism
