// The strip is a sequence of faces, each sharing an edge (its portal) with the next.
// Unrolling places each face beside the previous one across their portal, so the whole
// strip lies in one plane frame (it may overlap itself there: the funnel only ever
// compares a portal with the funnel it enters, so overlap does not matter).
#include "algorithms/geodesic/path_shortening.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "kernel/error.h"

namespace ism {
namespace {

constexpr double pi = 3.14159265358979323846;

struct Xy {
  double x = 0.0, y = 0.0;
};
Xy operator-(Xy a, Xy b) { return {a.x - b.x, a.y - b.y}; }
double cross(Xy a, Xy b) { return a.x * b.y - a.y * b.x; }
double dot(Xy a, Xy b) { return a.x * b.x + a.y * b.y; }
double norm(Xy a) { return std::sqrt(a.x * a.x + a.y * a.y); }

CGAL::Orientation orient(Xy a, Xy b, Xy c) {
  return CGAL::orientation(Point_2(a.x, a.y), Point_2(b.x, b.y), Point_2(c.x, c.y));
}

double distance_3(const Mesh& m, Vertex_index a, Vertex_index b) {
  return std::sqrt(CGAL::squared_distance(m.point(a), m.point(b)));
}

bool has_corner(const Mesh& m, Face_index f, Vertex_index v) {
  const auto corners = face_corners(f, m);
  return std::find(corners.begin(), corners.end(), v) != corners.end();
}

// The halfedge of f whose opposite lies in g, or null.
Halfedge_index portal_between(const Mesh& m, Face_index f, Face_index g) {
  for (Halfedge_index h : CGAL::halfedges_around_face(m.halfedge(f), m))
    if (m.face(m.opposite(h)) == g) return h;
  return Halfedge_index();
}

// The halfedge of f that ends at v. \pre v is a corner of f.
Halfedge_index into(const Mesh& m, Face_index f, Vertex_index v) {
  for (Halfedge_index h : CGAL::halfedges_around_face(m.halfedge(f), m))
    if (m.target(h) == v) return h;
  return Halfedge_index();
}

// The face after f around its corner v, turning one way (forward: across the edge
// leaving v in f) or the other (across the edge entering v); null at the border.
Face_index turn(const Mesh& m, Face_index f, Vertex_index v, bool forward) {
  const Halfedge_index h = into(m, f, v);
  return m.face(m.opposite(forward ? m.next(h) : h));
}

double corner_angle(const Mesh& m, Face_index f, Vertex_index v) {
  const Halfedge_index h = into(m, f, v);
  const Vector_3 a = m.point(m.source(h)) - m.point(v);
  const Vector_3 b = m.point(m.target(m.next(h))) - m.point(v);
  return std::atan2(std::sqrt(CGAL::cross_product(a, b).squared_length()), a * b);
}

double total_angle(const Mesh& m, Vertex_index v) {
  double sum = 0.0;
  for (Face_index f : CGAL::faces_around_target(m.halfedge(v), m))
    if (f != Face_index()) sum += corner_angle(m, f, v);
  return sum;
}

// The faces strictly between `from` and `to` around v, turning one way; nullopt when
// the border comes first. Their angle at v is added to *angle.
std::optional<std::vector<Face_index>> fan_between(const Mesh& m, Vertex_index v, Face_index from, Face_index to,
                                                   bool forward, double* angle) {
  std::vector<Face_index> between;
  *angle = 0.0;
  Face_index f = turn(m, from, v, forward);
  for (std::size_t guard = 0; f != to; f = turn(m, f, v, forward)) {
    if (f == Face_index() || f == from || ++guard > m.number_of_faces()) return std::nullopt;
    between.push_back(f);
    *angle += corner_angle(m, f, v);
  }
  return between;
}

// The face a segment of a traced path lies in: its face, or a face beside its edge.
Face_index segment_face(const Mesh& m, const TracedPath& path, std::size_t i) {
  if (path.faces[i] != Face_index()) return path.faces[i];
  const Face_index f = m.face(path.along[i]);
  return f != Face_index() ? f : m.face(m.opposite(path.along[i]));
}

Vertex_index vertex_of(const SurfacePoint& p) {
  const auto* v = std::get_if<SurfacePoint::OnVertex>(&p.where);
  if (v == nullptr) throw PreconditionError("shorten_path: the path must start and end at vertices");
  return v->vertex;
}

// The faces of a traced path, consecutive ones sharing an edge. Where the path passes
// through a vertex, the strip turns around it on the side of less angle, the side a
// shorter path would take.
std::vector<Face_index> strip_of(const Mesh& m, const TracedPath& path) {
  if (path.points.size() < 2 || path.faces.size() + 1 != path.points.size() || path.along.size() != path.faces.size())
    throw PreconditionError("shorten_path: a path needs two points or more and one face or edge per segment");
  std::vector<Face_index> strip{segment_face(m, path, 0)};
  for (std::size_t i = 1; i < path.faces.size(); ++i) {
    const Face_index next = segment_face(m, path, i);
    const Face_index last = strip.back();
    if (next == last) continue;
    if (portal_between(m, last, next) == Halfedge_index()) {
      const auto* v = std::get_if<SurfacePoint::OnVertex>(&path.points[i].where);
      if (v == nullptr) throw PreconditionError("shorten_path: consecutive segments share no face or edge");
      double angle_forward = 0.0, angle_backward = 0.0;
      const auto forward = fan_between(m, v->vertex, last, next, true, &angle_forward);
      const auto backward = fan_between(m, v->vertex, last, next, false, &angle_backward);
      if (!forward && !backward) throw PreconditionError("shorten_path: consecutive segments share no face or edge");
      const auto& fan = forward && (!backward || angle_forward <= angle_backward) ? *forward : *backward;
      strip.insert(strip.end(), fan.begin(), fan.end());
    }
    strip.push_back(next);
  }
  return strip;
}

// The strip in the plane: each face's corners and their positions.
struct Unrolled {
  std::vector<std::array<Vertex_index, 3>> corner;
  std::vector<std::array<Xy, 3>> xy;
  std::vector<Halfedge_index> portal;  // portal[j]: the halfedge of face j - 1 into face j (j >= 1)

  Xy at(std::size_t face, Vertex_index v) const {
    for (int k = 0; k < 3; ++k)
      if (corner[face][k] == v) return xy[face][k];
    return {};
  }
};

// The point c with |ac| and |bc| as in 3D, to the left of a -> b.
Xy apex_left_of(Xy a, Xy b, double ab, double ac, double bc) {
  const double x = (ac * ac - bc * bc + ab * ab) / (2.0 * ab);
  const double y = std::sqrt(std::max(0.0, ac * ac - x * x));
  const Xy d = b - a;
  const double len = norm(d);
  const Xy u{d.x / len, d.y / len};
  return {a.x + x * u.x - y * u.y, a.y + x * u.y + y * u.x};
}

Unrolled unroll(const Mesh& m, const std::vector<Face_index>& strip) {
  Unrolled out;
  out.corner.resize(strip.size());
  out.xy.resize(strip.size());
  out.portal.assign(strip.size(), Halfedge_index());
  {
    const Halfedge_index h = m.halfedge(strip[0]);
    const Vertex_index a = m.target(h), b = m.target(m.next(h)), c = m.source(h);
    const double ab = distance_3(m, a, b);
    out.corner[0] = {a, b, c};
    out.xy[0] = {Xy{0.0, 0.0}, Xy{ab, 0.0}, apex_left_of({0.0, 0.0}, {ab, 0.0}, ab, distance_3(m, a, c), distance_3(m, b, c))};
  }
  for (std::size_t j = 1; j < strip.size(); ++j) {
    const Halfedge_index h = portal_between(m, strip[j - 1], strip[j]);
    out.portal[j] = h;
    // In face j the shared edge runs target(h) -> source(h), the face on its left.
    const Vertex_index a = m.target(h), b = m.source(h), c = m.target(m.next(m.opposite(h)));
    const Xy pa = out.at(j - 1, a), pb = out.at(j - 1, b);
    out.corner[j] = {a, b, c};
    out.xy[j] = {pa, pb, apex_left_of(pa, pb, distance_3(m, a, b), distance_3(m, a, c), distance_3(m, b, c))};
  }
  return out;
}

struct End {
  Xy p;
  Vertex_index v;
};
struct Bend {
  End at;
  std::size_t portal;  // the funnel index it is an end of (0: source, n: target)
};

// The funnel algorithm on portals 0 .. n: 0 and n are the source and the target, j in
// between joins faces j - 1 and j with its ends on the left and right of the way. A
// side that is still at the apex (a portal ending at the apex's vertex) constrains
// nothing.
std::vector<Bend> funnel(const std::vector<End>& left, const std::vector<End>& right) {
  const std::size_t n = left.size() - 1;
  std::vector<Bend> bends{Bend{left[0], 0}};
  Xy apex = left[0].p, l = apex, r = apex;
  std::size_t li = 0, ri = 0;
  // Equal points are settled before any orientation test: a test on them is zero, the
  // one case the filter always passes to exact arithmetic.
  const auto same = [](Xy a, Xy b) { return a.x == b.x && a.y == b.y; };
  for (std::size_t j = 1; j <= n; ++j) {
    const Xy pr = right[j].p, pl = left[j].p;
    if (same(pr, r)) {
      ri = j;
    } else if (same(apex, r) || orient(apex, r, pr) != CGAL::RIGHT_TURN) {  // the right side does not widen
      if (same(apex, r) || same(apex, l) || orient(apex, l, pr) == CGAL::RIGHT_TURN) {
        r = pr, ri = j;
      } else {  // it crosses the left side: the path bends at the left end
        bends.push_back(Bend{left[li], li});
        apex = l, r = l, ri = li, j = li;
        continue;
      }
    }
    if (same(pl, l)) {
      li = j;
    } else if (same(apex, l) || orient(apex, l, pl) != CGAL::LEFT_TURN) {
      if (same(apex, l) || same(apex, r) || orient(apex, r, pl) == CGAL::LEFT_TURN) {
        l = pl, li = j;
      } else {
        bends.push_back(Bend{right[ri], ri});
        apex = r, l = r, li = ri, j = ri;
        continue;
      }
    }
  }
  if (bends.back().portal != n) bends.push_back(Bend{left[n], n});  // else it bent into the target
  return bends;
}

struct Shortest {
  Unrolled plane;
  std::vector<End> left, right;
  std::vector<Bend> bends;
  double length = 0.0;
};

Shortest shortest_in(const Mesh& m, const std::vector<Face_index>& strip, Vertex_index source, Vertex_index target) {
  Shortest s;
  s.plane = unroll(m, strip);
  const std::size_t n = strip.size();
  s.left.resize(n + 1), s.right.resize(n + 1);
  s.left[0] = s.right[0] = End{s.plane.at(0, source), source};
  s.left[n] = s.right[n] = End{s.plane.at(n - 1, target), target};
  for (std::size_t j = 1; j < n; ++j) {
    const Halfedge_index h = s.plane.portal[j];
    s.left[j] = End{s.plane.at(j, m.target(h)), m.target(h)};
    s.right[j] = End{s.plane.at(j, m.source(h)), m.source(h)};
  }
  s.bends = funnel(s.left, s.right);
  for (std::size_t k = 1; k < s.bends.size(); ++k) s.length += norm(s.bends[k].at.p - s.bends[k - 1].at.p);
  return s;
}

// Reroutes the strip around every bend that is shorter the other way: less than pi of
// angle at the vertex outside the strip. Returns the number of reroutes.
// `angles` caches total angles between rounds (a path bends at few vertices).
int flip_bends(const Mesh& m, const Shortest& s, std::vector<Face_index>& strip,
               std::vector<std::pair<Vertex_index, double>>& angles) {
  struct Reroute {
    std::size_t first, last;
    std::vector<Face_index> fan;
  };
  std::vector<Reroute> reroutes;
  const std::size_t n = strip.size();
  for (std::size_t k = 1; k + 1 < s.bends.size(); ++k) {
    const Bend& bend = s.bends[k];
    const Vertex_index w = bend.at.v;
    if (m.is_border(w)) continue;  // no way around the other side
    const Xy in = bend.at.p - s.bends[k - 1].at.p, out = s.bends[k + 1].at.p - bend.at.p;
    const double inside = pi + std::abs(std::atan2(cross(in, out), dot(in, out)));
    auto cached = std::find_if(angles.begin(), angles.end(), [w](const auto& a) { return a.first == w; });
    if (cached == angles.end()) cached = angles.insert(angles.end(), {w, total_angle(m, w)});
    // Angles are sums of atan2 in doubles, so this only chooses which strip the next
    // funnel is tried on (the margin spares flips around straight passes, which would
    // not shorten anything); a reroute is kept only if the length falls, and no side,
    // crossing or order of anything is read from it.
    if (cached->second - inside >= pi - 1e-12) continue;
    // The faces of the strip around w at this bend: first .. last.
    std::size_t first = bend.portal - 1, last = bend.portal;
    while (first > 0 && has_corner(m, strip[first - 1], w)) --first;
    while (last + 1 < n && has_corner(m, strip[last + 1], w)) ++last;
    const bool forward = turn(m, strip[first], w, true) == strip[first + 1];
    bool one_way = true;
    for (std::size_t i = first; i < last; ++i) one_way = one_way && turn(m, strip[i], w, forward) == strip[i + 1];
    if (!one_way) continue;
    double angle = 0.0;
    auto fan = fan_between(m, w, strip[first], strip[last], !forward, &angle);
    if (!fan) continue;
    if (!reroutes.empty() && reroutes.back().last >= first) continue;  // overlaps the previous bend's faces
    reroutes.push_back({first, last, std::move(*fan)});
  }
  for (auto it = reroutes.rbegin(); it != reroutes.rend(); ++it) {
    std::vector<Face_index> replaced{strip[it->first]};
    replaced.insert(replaced.end(), it->fan.begin(), it->fan.end());
    replaced.push_back(strip[it->last]);
    strip.erase(strip.begin() + static_cast<std::ptrdiff_t>(it->first),
                strip.begin() + static_cast<std::ptrdiff_t>(it->last) + 1);
    strip.insert(strip.begin() + static_cast<std::ptrdiff_t>(it->first), replaced.begin(), replaced.end());
  }
  return static_cast<int>(reroutes.size());
}

bool on_face(const Mesh& m, const SurfacePoint& p, Face_index f) {
  if (const auto* v = std::get_if<SurfacePoint::OnVertex>(&p.where)) return has_corner(m, f, v->vertex);
  const Halfedge_index h = std::get<SurfacePoint::OnEdge>(p.where).halfedge;
  return m.face(h) == f || m.face(m.opposite(h)) == f;
}

// The shortest path of the strip as a TracedPath: its bends, and its crossings of the
// portals between them (portals that end at a bend are passed at that vertex).
TracedPath as_traced_path(const Mesh& m, const std::vector<Face_index>& strip, const Shortest& s) {
  TracedPath path;
  path.length = s.length;
  std::vector<std::size_t> index;  // the funnel index of each point
  for (std::size_t k = 0; k < s.bends.size(); ++k) {
    if (k > 0) {
      const Bend &a = s.bends[k - 1], &b = s.bends[k];
      const Xy d = b.at.p - a.at.p;
      for (std::size_t j = a.portal + 1; j < b.portal; ++j) {
        const End &l = s.left[j], &r = s.right[j];
        if (l.v == a.at.v || l.v == b.at.v || r.v == a.at.v || r.v == b.at.v) continue;
        const double denominator = cross(l.p - r.p, d);
        const double t = denominator == 0.0 ? 0.5 : cross(a.at.p - r.p, d) / denominator;
        path.points.push_back(SurfacePoint::on_edge(s.plane.portal[j], std::clamp(t, 0.0, 1.0)));
        index.push_back(j);
      }
    }
    path.points.push_back(SurfacePoint::on_vertex(s.bends[k].at.v));
    index.push_back(s.bends[k].portal);
  }
  const std::size_t n = strip.size();
  for (std::size_t i = 0; i + 1 < path.points.size(); ++i) {
    const SurfacePoint &p = path.points[i], &q = path.points[i + 1];
    const auto* pv = std::get_if<SurfacePoint::OnVertex>(&p.where);
    const auto* qv = std::get_if<SurfacePoint::OnVertex>(&q.where);
    if (pv != nullptr && qv != nullptr) {
      const auto h = CGAL::halfedge(pv->vertex, qv->vertex, m);
      if (h.second) {  // two bends joined by an edge: the path runs along it
        path.faces.push_back(Face_index());
        path.along.push_back(h.first);
        continue;
      }
    }
    Face_index face = strip[std::min(index[i], n - 1)];
    for (std::size_t j = index[i] == 0 ? 0 : index[i] - 1; j <= std::min(index[i + 1], n - 1); ++j)
      if (on_face(m, p, strip[j]) && on_face(m, q, strip[j])) {
        face = strip[j];
        break;
      }
    path.faces.push_back(face);
    path.along.push_back(Halfedge_index());
  }
  return path;
}

}  // namespace

ShortenedPath shorten_path(const Mesh& mesh, const TracedPath& path, const PathShorteningOptions& options) {
  const Vertex_index source = vertex_of(path.points.front()), target = vertex_of(path.points.back());
  std::vector<Face_index> strip = strip_of(mesh, path);
  ShortenedPath result;
  std::vector<Face_index> best_strip;
  Shortest best;
  std::vector<std::pair<Vertex_index, double>> angles;
  for (int round = 0; round < std::max(1, options.max_rounds); ++round) {
    Shortest s = shortest_in(mesh, strip, source, target);
    ++result.rounds;
    // Each reroute shortens the path in exact arithmetic; stop when rounding says not.
    if (round > 0 && !(s.length < best.length)) break;
    best = std::move(s);
    best_strip = strip;
    const int flips = flip_bends(mesh, best, strip, angles);
    if (flips == 0) break;
    result.flips += flips;
  }
  result.path = as_traced_path(mesh, best_strip, best);
  return result;
}

}  // namespace ism
