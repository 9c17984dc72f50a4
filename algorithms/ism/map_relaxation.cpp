#include "algorithms/ism/map_relaxation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <type_traits>
#include <utility>

#include "algorithms/map/map_builder.h"
#include "algorithms/map/stretch.h"
#include "algorithms/morph/morph.h"
#include "algorithms/parameterization/disk_map.h"
#include "kernel/error.h"
#include "kernel/mesh.h"
#include "kernel/run_jobs.h"
#include "kernel/stopwatch.h"
#include "kernel/topology.h"

namespace ism {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();
constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

// A point of the region's chart in exact rationals (every double converts exactly).
struct RationalPoint {
  Exact_rational x, y;
  bool operator==(const RationalPoint& o) const { return x == o.x && y == o.y; }
};

Exact_rational orientation(const RationalPoint& a, const RationalPoint& b, const RationalPoint& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

double orientation(const Point_2& a, const Point_2& b, const Point_2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

// Barycentric coordinates of q in triangle t (its orientation d != 0).
template <class P, class FT>
std::array<FT, 3> barycentric(const std::array<P, 3>& t, const P& q, const FT& d) {
  return {orientation(q, t[1], t[2]) / d, orientation(t[0], q, t[2]) / d, orientation(t[0], t[1], q) / d};
}

// The part of convex polygon `poly` on the left of (or on) every edge of the
// counterclockwise triangle `clip` (Sutherland-Hodgman), consecutive repeats removed.
template <class P, class FT>
std::vector<P> clip_to_triangle(std::vector<P> poly, const std::array<P, 3>& clip) {
  for (int e = 0; e < 3 && !poly.empty(); ++e) {
    const P& e0 = clip[e];
    const P& e1 = clip[(e + 1) % 3];
    std::vector<P> out;
    out.reserve(poly.size() + 1);
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const P& a = poly[i];
      const P& b = poly[(i + 1) % poly.size()];
      const FT fa = orientation(e0, e1, a), fb = orientation(e0, e1, b);
      if (fa >= 0) out.push_back(a);
      if ((fa > 0 && fb < 0) || (fa < 0 && fb > 0)) {
        const FT s = fa / (fa - fb);
        if constexpr (std::is_same_v<P, Point_2>)
          out.push_back(Point_2(a.x() + s * (b.x() - a.x()), a.y() + s * (b.y() - a.y())));
        else
          out.push_back(P{a.x + s * (b.x - a.x), a.y + s * (b.y - a.y)});
      }
    }
    poly = std::move(out);
  }
  std::vector<P> unique;
  for (const P& p : poly)
    if (unique.empty() || !(unique.back() == p)) unique.push_back(p);
  while (unique.size() > 1 && unique.front() == unique.back()) unique.pop_back();
  return unique;
}

// Per vertex (of a triangle list): its faces.
std::vector<std::vector<std::uint32_t>> faces_by_vertex(const MapMesh& mesh) {
  std::vector<std::vector<std::uint32_t>> out(mesh.points.size());
  for (std::uint32_t f = 0; f < mesh.triangles.size(); ++f)
    for (std::uint32_t v : mesh.triangles[f]) out[v].push_back(f);
  return out;
}

// What the map looks like from one side, rebuilt after every kept move.
struct MapIndex {
  std::vector<std::vector<std::uint32_t>> cells_of_face_a;
  std::vector<std::uint32_t> node_of_vertex_a, node_of_vertex_b;
  double total_a = 0, total_b = 0;

  MapIndex(const InterSurfaceMap& map, double area_a, double area_b)
      : cells_of_face_a(map.mesh_a.triangles.size()),
        node_of_vertex_a(map.mesh_a.points.size(), none),
        node_of_vertex_b(map.mesh_b.points.size(), none) {
    for (std::uint32_t c = 0; c < map.cell_count(); ++c) cells_of_face_a[map.cell_face_a[c]].push_back(c);
    for (std::uint32_t n = 0; n < map.nodes.size(); ++n) {
      if (map.nodes[n].on_a.kind == MapPlace::Kind::vertex) node_of_vertex_a[map.nodes[n].on_a.ids[0]] = n;
      if (map.nodes[n].on_b.kind == MapPlace::Kind::vertex) node_of_vertex_b[map.nodes[n].on_b.ids[0]] = n;
    }
    total_a = area_a;
    total_b = area_b;
  }
};

// A node of the ring's link, in order around v.
struct LinkNode {
  std::uint32_t node = 0;
  RationalPoint chart;
  Point_2 chart_d;       // rounded, for energies
  Point_3 on_a;          // rounded, for energies
  std::size_t edge = 0;  // the link edge (a_i, b_i) it starts a segment of
  Exact_rational t;      // its fraction from a_i to b_i
};

// The other mesh's face in the chart.
struct ChartFace {
  std::uint32_t face = 0;
  std::array<std::uint32_t, 3> local{};  // its corners (file order) among the region's vertices
  std::array<Point_2, 3> chart;
  std::array<Point_3, 3> space;
  Point_2 low, high;  // bounding box in the chart
};

struct Region {
  std::uint32_t v = 0;
  std::vector<std::uint32_t> faces;               // the ring's faces of A, counterclockwise
  std::vector<std::array<std::uint32_t, 2>> link;  // per face (v, a_i, b_i): (a_i, b_i)
  std::vector<std::uint32_t> cells;               // the cells they hold now
  std::vector<std::uint32_t> vertices_b;          // sorted; local index = position
  std::vector<Point_2> uv;                        // chart of each of them
  std::vector<ChartFace> faces_b;
  std::vector<LinkNode> ring;
  Point_3 v_position;
  Point_2 start;  // v's image in the chart
};

std::uint32_t local_vertex(const Region& r, std::uint32_t v) {
  const auto it = std::lower_bound(r.vertices_b.begin(), r.vertices_b.end(), v);
  return it != r.vertices_b.end() && *it == v ? static_cast<std::uint32_t>(it - r.vertices_b.begin()) : none;
}

// The chart point of a place on B, exact; nothing when it is not in the region.
std::optional<RationalPoint> chart_point(const Region& r, const MapPlace& place, const std::vector<Triangle>& triangles) {
  const WeightedCorners wc = weighted_corners(place, triangles);
  RationalPoint out{0, 0};
  Exact_rational total = 0;
  for (int k = 0; k < wc.count; ++k) {
    const std::uint32_t l = local_vertex(r, wc.vertices[k]);
    if (l == none) return std::nullopt;
    const Exact_rational w = wc.weights[k];
    out.x += w * Exact_rational(r.uv[l].x());
    out.y += w * Exact_rational(r.uv[l].y());
    total += w;
  }
  out.x /= total;
  out.y /= total;
  return out;
}

// The ring of v, its cells and its image laid out in a chart; nothing when v cannot be
// moved this way (boundary vertex, repeated link vertices, region not a disk or too big).
std::optional<Region> lay_out_region(const InterSurfaceMap& map, const MapIndex& index,
                                     const std::vector<std::uint32_t>& star, std::uint32_t v,
                                     std::size_t max_region_faces) {
  Region r;
  r.v = v;
  // Chain the faces (v, a, b) into one cycle: b of one face is a of the next.
  std::vector<std::array<std::uint32_t, 3>> rotated;
  for (std::uint32_t f : star) {
    Triangle t = map.mesh_a.triangles[f];
    while (t[0] != v) std::rotate(t.begin(), t.begin() + 1, t.end());
    rotated.push_back({f, t[1], t[2]});
  }
  if (rotated.size() < 3) return std::nullopt;
  std::vector<bool> used(rotated.size(), false);
  std::size_t at = 0;
  for (std::size_t step = 0; step < rotated.size(); ++step) {
    used[at] = true;
    r.faces.push_back(rotated[at][0]);
    r.link.push_back({rotated[at][1], rotated[at][2]});
    if (step + 1 == rotated.size()) break;
    std::size_t next = rotated.size();
    for (std::size_t k = 0; k < rotated.size(); ++k)
      if (!used[k] && rotated[k][1] == rotated[at][2]) {
        if (next != rotated.size()) return std::nullopt;  // not a manifold ring
        next = k;
      }
    if (next == rotated.size()) return std::nullopt;  // a boundary vertex
    at = next;
  }
  if (r.link.back()[1] != r.link.front()[0]) return std::nullopt;
  {
    std::vector<std::uint32_t> around;
    for (const auto& e : r.link) around.push_back(e[0]);
    std::sort(around.begin(), around.end());
    if (std::adjacent_find(around.begin(), around.end()) != around.end()) return std::nullopt;
  }

  // The cells and the faces of B they touch.
  std::vector<std::uint32_t> faces_b;
  for (std::uint32_t f : r.faces)
    for (std::uint32_t c : index.cells_of_face_a[f]) {
      r.cells.push_back(c);
      faces_b.push_back(map.cell_face_b[c]);
    }
  std::sort(faces_b.begin(), faces_b.end());
  faces_b.erase(std::unique(faces_b.begin(), faces_b.end()), faces_b.end());
  if (faces_b.size() > max_region_faces) return std::nullopt;
  for (std::uint32_t f : faces_b)
    for (std::uint32_t w : map.mesh_b.triangles[f]) r.vertices_b.push_back(w);
  std::sort(r.vertices_b.begin(), r.vertices_b.end());
  r.vertices_b.erase(std::unique(r.vertices_b.begin(), r.vertices_b.end()), r.vertices_b.end());

  // Flatten those faces; they must form a topological disk.
  TriangleSoup soup;
  for (std::uint32_t w : r.vertices_b) soup.points.push_back(map.mesh_b.points[w]);
  for (std::uint32_t f : faces_b) {
    const Triangle& t = map.mesh_b.triangles[f];
    soup.triangles.push_back({local_vertex(r, t[0]), local_vertex(r, t[1]), local_vertex(r, t[2])});
  }
  soup.source_face.resize(soup.triangles.size());
  for (std::size_t i = 0; i < soup.source_face.size(); ++i) soup.source_face[i] = static_cast<Index>(i);
  soup.file_faces = soup.triangles.size();
  try {
    const Mesh patch = build_mesh(soup);
    if (patch.number_of_vertices() != soup.points.size() || boundary_loop_count(patch) != 1 ||
        euler_characteristic(patch) != 1)
      return std::nullopt;
    DiskMapOptions disk;
    disk.method = DiskMethod::mean_value;
    DiskMap chart = map_to_disk(patch, disk);
    if (!chart.locally_injective) return std::nullopt;
    r.uv = std::move(chart.uv);
  } catch (const PreconditionError&) {
    return std::nullopt;
  }
  for (std::size_t i = 0; i < faces_b.size(); ++i) {
    ChartFace cf;
    cf.face = faces_b[i];
    const Triangle& t = map.mesh_b.triangles[cf.face];
    for (int k = 0; k < 3; ++k) {
      cf.local[k] = soup.triangles[i][k];
      cf.chart[k] = r.uv[cf.local[k]];
      cf.space[k] = map.mesh_b.points[t[k]];
    }
    cf.low = Point_2(std::min({cf.chart[0].x(), cf.chart[1].x(), cf.chart[2].x()}),
                     std::min({cf.chart[0].y(), cf.chart[1].y(), cf.chart[2].y()}));
    cf.high = Point_2(std::max({cf.chart[0].x(), cf.chart[1].x(), cf.chart[2].x()}),
                      std::max({cf.chart[0].y(), cf.chart[1].y(), cf.chart[2].y()}));
    r.faces_b.push_back(cf);
  }

  // The link's nodes in order: per edge (a_i, b_i), the nodes of its cells on that
  // closed edge by their fraction from a_i, b_i left to the next edge.
  for (std::size_t i = 0; i < r.faces.size(); ++i) {
    const std::uint32_t a = r.link[i][0], b = r.link[i][1];
    std::vector<std::pair<Exact_rational, std::uint32_t>> on_edge;
    for (std::uint32_t c : index.cells_of_face_a[r.faces[i]])
      for (std::uint32_t k = map.cell_offsets[c]; k < map.cell_offsets[c + 1]; ++k) {
        const std::uint32_t n = map.cell_nodes[k];
        const MapPlace& p = map.nodes[n].on_a;
        if (p.kind == MapPlace::Kind::vertex && p.ids[0] == a) on_edge.emplace_back(Exact_rational(0), n);
        if (p.kind == MapPlace::Kind::edge && ((p.ids[0] == a && p.ids[1] == b) || (p.ids[0] == b && p.ids[1] == a))) {
          const double wb = p.ids[0] == b ? p.weights[0] : p.weights[1];
          on_edge.emplace_back(Exact_rational(wb) / (Exact_rational(p.weights[0]) + Exact_rational(p.weights[1])), n);
        }
      }
    std::sort(on_edge.begin(), on_edge.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    on_edge.erase(std::unique(on_edge.begin(), on_edge.end(),
                              [](const auto& x, const auto& y) { return x.second == y.second; }),
                  on_edge.end());
    if (on_edge.empty() || on_edge.front().second != index.node_of_vertex_a[a]) return std::nullopt;
    for (std::size_t k = 1; k < on_edge.size(); ++k)
      if (!(on_edge[k - 1].first < on_edge[k].first)) return std::nullopt;
    for (const auto& [t, n] : on_edge) {
      LinkNode ln;
      ln.node = n;
      const std::optional<RationalPoint> q = chart_point(r, map.nodes[n].on_b, map.mesh_b.triangles);
      if (!q) return std::nullopt;
      ln.chart = *q;
      ln.chart_d = Point_2(round_to_double(q->x), round_to_double(q->y));
      ln.on_a = place_position(map.nodes[n].on_a, map.mesh_a);
      ln.edge = i;
      ln.t = t;
      r.ring.push_back(std::move(ln));
    }
  }
  const std::uint32_t own = index.node_of_vertex_a[v];
  if (own == none) return std::nullopt;
  const std::optional<RationalPoint> s = chart_point(r, map.nodes[own].on_b, map.mesh_b.triangles);
  if (!s) return std::nullopt;
  r.start = Point_2(round_to_double(s->x), round_to_double(s->y));
  r.v_position = map.mesh_a.points[v];
  return r;
}

// The A-side weights over (v, a_i, b_i) of the link node after ring[k] on edge i.
Exact_rational next_fraction(const Region& r, std::size_t k) {
  const LinkNode& next = r.ring[(k + 1) % r.ring.size()];
  return next.edge == r.ring[k].edge ? next.t : Exact_rational(1);
}

// The stretch (sum of E_ab and E_ba terms) of the fan from p, in doubles; infinite
// when p is not strictly inside the kernel of the link polygon (in doubles).
double fan_energy(const Region& r, const Point_2& p, const MapIndex& index) {
  double sum = 0;
  const std::size_t n = r.ring.size();
  for (std::size_t k = 0; k < n; ++k) {
    const LinkNode& c0 = r.ring[k];
    const LinkNode& c1 = r.ring[(k + 1) % n];
    const std::array<Point_2, 3> s{p, c0.chart_d, c1.chart_d};
    const double d = orientation(s[0], s[1], s[2]);
    if (!(d > 0)) return infinity;
    const std::array<Point_3, 3> on_a{r.v_position, c0.on_a, c1.on_a};
    const double lx = std::min({s[0].x(), s[1].x(), s[2].x()}), hx = std::max({s[0].x(), s[1].x(), s[2].x()});
    const double ly = std::min({s[0].y(), s[1].y(), s[2].y()}), hy = std::max({s[0].y(), s[1].y(), s[2].y()});
    for (const ChartFace& f : r.faces_b) {
      if (f.high.x() < lx || f.low.x() > hx || f.high.y() < ly || f.low.y() > hy) continue;
      const std::vector<Point_2> piece =
          clip_to_triangle<Point_2, double>({f.chart[0], f.chart[1], f.chart[2]}, s);
      if (piece.size() < 3) continue;
      const double df = orientation(f.chart[0], f.chart[1], f.chart[2]);
      auto lift = [&](const Point_2& q) {
        const std::array<double, 3> la = barycentric(s, q, d), lb = barycentric(f.chart, q, df);
        const Point_3 qa(la[0] * on_a[0].x() + la[1] * on_a[1].x() + la[2] * on_a[2].x(),
                         la[0] * on_a[0].y() + la[1] * on_a[1].y() + la[2] * on_a[2].y(),
                         la[0] * on_a[0].z() + la[1] * on_a[1].z() + la[2] * on_a[2].z());
        const Point_3 qb(lb[0] * f.space[0].x() + lb[1] * f.space[1].x() + lb[2] * f.space[2].x(),
                         lb[0] * f.space[0].y() + lb[1] * f.space[1].y() + lb[2] * f.space[2].y(),
                         lb[0] * f.space[0].z() + lb[1] * f.space[1].z() + lb[2] * f.space[2].z());
        return std::make_pair(qa, qb);
      };
      const auto q0 = lift(piece[0]);
      auto qi = lift(piece[1]);
      for (std::size_t i = 2; i < piece.size(); ++i) {
        const auto qj = lift(piece[i]);
        const StretchTerms t =
            stretch_terms({q0.first, qi.first, qj.first}, {q0.second, qi.second, qj.second}, index.total_a, index.total_b);
        sum += t.a_to_b + t.b_to_a;
        qi = qj;
      }
    }
  }
  return sum;
}

// The stretch of the cells the region holds now.
double current_energy(const InterSurfaceMap& map, const Region& r, const MapIndex& index) {
  double sum = 0;
  for (std::uint32_t c : r.cells) {
    std::vector<std::pair<Point_3, Point_3>> q;
    for (std::uint32_t k = map.cell_offsets[c]; k < map.cell_offsets[c + 1]; ++k) {
      const MapNode& n = map.nodes[map.cell_nodes[k]];
      q.emplace_back(place_position(n.on_a, map.mesh_a), place_position(n.on_b, map.mesh_b));
    }
    for (std::size_t i = 1; i + 1 < q.size(); ++i) {
      const StretchTerms t = stretch_terms({q[0].first, q[i].first, q[i + 1].first},
                                           {q[0].second, q[i].second, q[i + 1].second}, index.total_a, index.total_b);
      sum += t.a_to_b + t.b_to_a;
    }
  }
  return sum;
}

// How far p can go along d (unit) and stay strictly inside the kernel, in doubles.
double chord_length(const Region& r, const Point_2& p, const Vector_2& d) {
  double t_max = infinity;
  const std::size_t n = r.ring.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Point_2& a = r.ring[k].chart_d;
    const Point_2& b = r.ring[(k + 1) % n].chart_d;
    const double f = orientation(a, b, p);
    const double slope = (b.x() - a.x()) * d.y() - (b.y() - a.y()) * d.x();
    if (slope < 0) t_max = std::min(t_max, f / -slope);
  }
  return t_max;
}

// Steepest descent from the start, golden section on each chord.
std::pair<Point_2, double> search(const Region& r, const MapIndex& index, const MapRelaxationOptions& options) {
  Point_2 p = r.start;
  double e = fan_energy(r, p, index);
  if (!std::isfinite(e)) return {p, e};
  double extent = 0;
  for (const LinkNode& c : r.ring) extent = std::max(extent, std::sqrt(CGAL::squared_distance(c.chart_d, p)));
  for (int it = 0; it < options.line_searches; ++it) {
    const double h = 1e-5 * extent;  // central differences of the energy: decides no topology
    const double ex0 = fan_energy(r, Point_2(p.x() - h, p.y()), index);
    const double ex1 = fan_energy(r, Point_2(p.x() + h, p.y()), index);
    const double ey0 = fan_energy(r, Point_2(p.x(), p.y() - h), index);
    const double ey1 = fan_energy(r, Point_2(p.x(), p.y() + h), index);
    if (!(std::isfinite(ex0) && std::isfinite(ex1) && std::isfinite(ey0) && std::isfinite(ey1))) break;
    const Vector_2 g((ex1 - ex0) / (2 * h), (ey1 - ey0) / (2 * h));
    const double norm = std::sqrt(g.squared_length());
    if (!(norm > 0)) break;
    const Vector_2 d = -g / norm;
    const double t_max = chord_length(r, p, d);
    if (!(t_max > 0) || !std::isfinite(t_max)) break;
    // Golden section on [0, 0.98 t_max] (the far end touches the kernel's boundary).
    constexpr double phi = 0.6180339887498949;
    double lo = 0, hi = 0.98 * t_max;
    double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
    double f1 = fan_energy(r, p + x1 * d, index), f2 = fan_energy(r, p + x2 * d, index);
    for (int k = 0; k < options.line_evaluations; ++k) {
      if (f1 <= f2) {
        hi = x2, x2 = x1, f2 = f1;
        x1 = hi - phi * (hi - lo);
        f1 = fan_energy(r, p + x1 * d, index);
      } else {
        lo = x1, x1 = x2, f1 = f2;
        x2 = lo + phi * (hi - lo);
        f2 = fan_energy(r, p + x2 * d, index);
      }
    }
    const double t = f1 <= f2 ? x1 : x2;
    const double f = std::min(f1, f2);
    if (!(f < e)) break;
    p = p + t * d;
    e = f;
  }
  return {p, e};
}

// Exact weights over face `face`'s corners (file order) from weights over `corners`.
ExactSurfacePoint::InFace in_face(std::uint32_t face, const Triangle& file_order,
                                  const std::array<std::uint32_t, 3>& corners, const std::array<Exact_rational, 3>& w) {
  ExactSurfacePoint::InFace out{Face_index(face), {Exact_rational(0), Exact_rational(0), Exact_rational(0)}};
  for (int k = 0; k < 3; ++k)
    for (int s = 0; s < 3; ++s)
      if (file_order[s] == corners[k]) out.weights[s] += w[k];
  return out;
}

// A move computed against the map as it was: the ring's new cells, exactly, with their
// nodes. Moves of vertices that share no face of A change disjoint cells and nodes (a
// ring's link keeps its nodes, and a vertex of B lies in one face, edge or vertex of
// A), so any set of them applied together gives the map that applying them one by one
// in their order gives.
struct LocalMove {
  std::uint32_t v = 0;
  std::vector<std::uint32_t> faces;  // the ring's faces of A
  std::vector<std::uint32_t> cells;  // the cells they replace
  InterSurfaceMap local;             // the new cells over local nodes
  // Per local node: the map's node it is (the link's, v's own or a vertex of B's) or
  // none for a new node; whether it gives that node a new place (v's and B's vertices').
  std::vector<std::uint32_t> global;
  std::vector<bool> new_place;
};

// The ring's cells replaced by the fan from p, exactly; nothing when p is not strictly
// inside the kernel (exact), lands on one of B's vertices, or a weight rounds to zero.
std::optional<LocalMove> compute_move(const InterSurfaceMap& map, const Region& r, const MapIndex& index,
                                      const Point_2& p_d) {
  const RationalPoint p{Exact_rational(p_d.x()), Exact_rational(p_d.y())};
  const std::size_t n = r.ring.size();
  for (std::size_t k = 0; k < n; ++k)
    if (!(CGAL::sign(orientation(p, r.ring[k].chart, r.ring[(k + 1) % n].chart)) == CGAL::POSITIVE)) return std::nullopt;
  // p and the chart's vertices are the stored doubles themselves, so == is exact here.
  for (const Point_2& w : r.uv)
    if (w.x() == p_d.x() && w.y() == p_d.y()) return std::nullopt;

  try {
    MapBuilder builder(map.mesh_a.points, map.mesh_a.triangles, map.mesh_b.points, map.mesh_b.triangles);
    std::vector<std::uint32_t> link_local(n);  // the link's nodes, unchanged
    std::vector<std::uint32_t> global_of_link;  // by local id: the global node, or none
    for (std::size_t k = 0; k < n; ++k) {
      link_local[k] = builder.add_node(map.nodes[r.ring[k].node]);
      if (global_of_link.size() <= link_local[k]) global_of_link.resize(link_local[k] + 1, none);
      global_of_link[link_local[k]] = r.ring[k].node;
    }
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t k1 = (k + 1) % n;
      const std::size_t edge = r.ring[k].edge;
      const std::uint32_t face_a = r.faces[edge];
      const std::array<std::uint32_t, 3> corners_a{r.v, r.link[edge][0], r.link[edge][1]};
      // A-side weights over (v, a, b) of the fan triangle's corners.
      const Exact_rational t0 = r.ring[k].t, t1 = next_fraction(r, k);
      const std::array<RationalPoint, 3> s{p, r.ring[k].chart, r.ring[k1].chart};
      const Exact_rational d = orientation(s[0], s[1], s[2]);
      // The fan triangle's bounding box, exact: a face of B outside it cannot meet it.
      const Exact_rational low_x = std::min({s[0].x, s[1].x, s[2].x}), high_x = std::max({s[0].x, s[1].x, s[2].x});
      const Exact_rational low_y = std::min({s[0].y, s[1].y, s[2].y}), high_y = std::max({s[0].y, s[1].y, s[2].y});
      for (const ChartFace& f : r.faces_b) {
        if (Exact_rational(f.high.x()) < low_x || Exact_rational(f.low.x()) > high_x ||
            Exact_rational(f.high.y()) < low_y || Exact_rational(f.low.y()) > high_y)
          continue;
        const std::array<RationalPoint, 3> fc{RationalPoint{f.chart[0].x(), f.chart[0].y()},
                                              RationalPoint{f.chart[1].x(), f.chart[1].y()},
                                              RationalPoint{f.chart[2].x(), f.chart[2].y()}};
        const std::vector<RationalPoint> piece =
            clip_to_triangle<RationalPoint, Exact_rational>({fc[0], fc[1], fc[2]}, s);
        if (piece.size() < 3) continue;
        Exact_rational area = 0;
        for (std::size_t i = 1; i + 1 < piece.size(); ++i) area += orientation(piece[0], piece[i], piece[i + 1]);
        if (CGAL::sign(area) != CGAL::POSITIVE) continue;
        const Exact_rational df = orientation(fc[0], fc[1], fc[2]);
        std::vector<std::uint32_t> ids;
        for (const RationalPoint& q : piece) {
          if (q == s[1]) {
            ids.push_back(link_local[k]);
            continue;
          }
          if (q == s[2]) {
            ids.push_back(link_local[k1]);
            continue;
          }
          const std::array<Exact_rational, 3> l = barycentric(s, q, d);
          // (v, a, b) weights: p is v; a link node at fraction t is (0, 1 - t, t).
          const std::array<Exact_rational, 3> wa{l[0], l[1] * (1 - t0) + l[2] * (1 - t1), l[1] * t0 + l[2] * t1};
          const std::array<Exact_rational, 3> wb = barycentric(fc, q, df);
          ids.push_back(builder.add_node(in_face(face_a, map.mesh_a.triangles[face_a], corners_a, wa),
                                         in_face(f.face, map.mesh_b.triangles[f.face], map.mesh_b.triangles[f.face], wb)));
        }
        builder.add_cell(face_a, f.face, ids);
      }
    }
    LocalMove move;
    move.v = r.v;
    move.faces = r.faces;
    move.cells = r.cells;
    move.local = builder.finish(map.options_json);
    const std::uint32_t own = index.node_of_vertex_a[r.v];
    move.global.assign(move.local.nodes.size(), none);
    move.new_place.assign(move.local.nodes.size(), true);
    for (std::uint32_t l = 0; l < move.local.nodes.size(); ++l) {
      const MapNode& ln = move.local.nodes[l];
      if (l < global_of_link.size() && global_of_link[l] != none) {
        move.global[l] = global_of_link[l];
        move.new_place[l] = false;
      } else if (ln.on_a.kind == MapPlace::Kind::vertex) {
        if (ln.on_a.ids[0] != r.v) return std::nullopt;  // only v is inside the ring on A
        move.global[l] = own;
      } else if (ln.on_b.kind == MapPlace::Kind::vertex && index.node_of_vertex_b[ln.on_b.ids[0]] != own) {
        move.global[l] = index.node_of_vertex_b[ln.on_b.ids[0]];
      }
    }
    return move;
  } catch (const PreconditionError&) {
    return std::nullopt;  // a weight rounded to zero
  }
}

// The map with the moves' cells replaced: the cells outside every ring in their
// order, then each move's new cells in the moves' order; nodes no cell uses any more
// (the old crossings inside the rings) go, the others keep their order and new ones
// follow. \pre the moves' rings share no face.
InterSurfaceMap apply_moves(const InterSurfaceMap& map, const std::vector<const LocalMove*>& moves) {
  InterSurfaceMap out;
  out.mesh_a = map.mesh_a;
  out.mesh_b = map.mesh_b;
  out.options_json = map.options_json;
  std::vector<MapNode> nodes = map.nodes;
  std::vector<std::vector<std::uint32_t>> global(moves.size());
  std::vector<bool> replaced(map.cell_count(), false);
  for (std::size_t m = 0; m < moves.size(); ++m) {
    const LocalMove& move = *moves[m];
    global[m] = move.global;
    for (std::uint32_t l = 0; l < move.local.nodes.size(); ++l) {
      std::uint32_t& g = global[m][l];
      if (g == none) {
        g = static_cast<std::uint32_t>(nodes.size());
        nodes.push_back(move.local.nodes[l]);
      } else if (move.new_place[l]) {
        nodes[g] = move.local.nodes[l];
      }
    }
    for (std::uint32_t c : move.cells) replaced[c] = true;
  }
  std::vector<std::uint32_t> corner;
  for (std::uint32_t c = 0; c < map.cell_count(); ++c) {
    if (replaced[c]) continue;
    corner.assign(map.cell_nodes.begin() + map.cell_offsets[c], map.cell_nodes.begin() + map.cell_offsets[c + 1]);
    out.add_cell(map.cell_face_a[c], map.cell_face_b[c], corner);
  }
  for (std::size_t m = 0; m < moves.size(); ++m) {
    const InterSurfaceMap& local = moves[m]->local;
    for (std::uint32_t c = 0; c < local.cell_count(); ++c) {
      corner.clear();
      for (std::uint32_t k = local.cell_offsets[c]; k < local.cell_offsets[c + 1]; ++k)
        corner.push_back(global[m][local.cell_nodes[k]]);
      out.add_cell(local.cell_face_a[c], local.cell_face_b[c], corner);
    }
  }
  std::vector<std::uint32_t> renumber(nodes.size(), none);
  for (std::uint32_t id : out.cell_nodes) renumber[id] = 0;
  std::uint32_t next = 0;
  for (std::uint32_t i = 0; i < nodes.size(); ++i)
    if (renumber[i] == 0) {
      renumber[i] = next++;
      out.nodes.push_back(nodes[i]);
    }
  for (std::uint32_t& id : out.cell_nodes) id = renumber[id];
  return out;
}

// The movable vertices of A in classes of pairwise non-adjacent ones, whose rings share
// no face: greedily in increasing id, each in the lowest class none of its neighbours
// is in; each class in increasing id.
std::vector<std::vector<std::uint32_t>> independent_classes(const MapMesh& mesh, const std::vector<bool>& fixed) {
  std::vector<std::vector<std::uint32_t>> neighbours(mesh.points.size());
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) neighbours[t[k]].push_back(t[(k + 1) % 3]), neighbours[t[(k + 1) % 3]].push_back(t[k]);
  std::vector<std::uint32_t> class_of(mesh.points.size(), none);
  std::vector<std::vector<std::uint32_t>> classes;
  std::vector<bool> taken;
  for (std::uint32_t v = 0; v < mesh.points.size(); ++v) {
    if (!fixed.empty() && fixed[v]) continue;
    taken.assign(classes.size() + 1, false);
    for (std::uint32_t w : neighbours[v])
      if (class_of[w] != none) taken[class_of[w]] = true;
    const std::uint32_t c = static_cast<std::uint32_t>(std::find(taken.begin(), taken.end(), false) - taken.begin());
    if (c == classes.size()) classes.emplace_back();
    classes[c].push_back(v);
    class_of[v] = c;
  }
  return classes;
}

// What trying to move one vertex gave.
struct Attempt {
  enum class Kind { skipped, not_lower, move } kind = Kind::skipped;
  std::optional<LocalMove> move;
};

Attempt attempt_move(const InterSurfaceMap& map, const MapIndex& index, const std::vector<std::uint32_t>& star,
                     std::uint32_t v, const MapRelaxationOptions& options) {
  Attempt out;
  const std::optional<Region> region = lay_out_region(map, index, star, v, options.max_region_faces);
  if (!region) return out;
  const double before = current_energy(map, *region, index);
  const auto [p, after] = search(*region, index, options);
  // Kept only when clearly lower: both sums are the same energy in doubles (what the
  // map looks like is decided by the exact construction and the certificate).
  if (!(std::isfinite(after) && after < before * (1 - 1e-9))) {
    out.kind = Attempt::Kind::not_lower;
    return out;
  }
  out.move = compute_move(map, *region, index, p);
  if (out.move) out.kind = Attempt::Kind::move;
  return out;
}

// What a pass over one side reads: the meshes never change, so neither do their stars
// and areas.
struct SideContext {
  std::vector<std::vector<std::uint32_t>> star;
  double area_a = 0, area_b = 0;
};

// One step: the moves of `vertices` (pairwise non-adjacent) computed at once against
// the same map (on options.threads threads), applied together and certified together,
// as the changed faces of one step. When that step does not certify, the moves are
// certified one at a time and the refused ones undone.
void relax_step(InterSurfaceMap& map, MapIndex& index, const std::vector<std::uint32_t>& vertices,
                const SideContext& side, const MapRelaxationOptions& options, MapRelaxationReport& report) {
  std::vector<Attempt> attempts(vertices.size());
  run_jobs(vertices.size(), options.threads,
           [&](std::size_t j) { attempts[j] = attempt_move(map, index, side.star[vertices[j]], vertices[j], options); });
  std::vector<const LocalMove*> moves;
  std::vector<std::uint32_t> faces;
  for (const Attempt& a : attempts) {
    if (a.kind == Attempt::Kind::skipped) {
      ++report.regions_skipped;
      continue;
    }
    ++report.moves_tried;
    if (a.kind == Attempt::Kind::not_lower) {
      ++report.moves_not_lower;
      continue;
    }
    moves.push_back(&*a.move);
    faces.insert(faces.end(), a.move->faces.begin(), a.move->faces.end());
  }
  if (moves.empty()) return;
  InterSurfaceMap next = apply_moves(map, moves);
  bool certified = true;
  if (options.certify_step) {
    ++report.steps_certified;
    certified = options.certify_step(next, faces);
  }
  if (certified) {
    report.moves_kept += moves.size();
  } else {
    std::vector<const LocalMove*> kept;
    for (const LocalMove* m : moves) {
      kept.push_back(m);
      InterSurfaceMap trial = apply_moves(map, kept);
      ++report.steps_certified;
      if (options.certify_step(trial, m->faces)) {
        next = std::move(trial);
        ++report.moves_kept;
      } else {
        kept.pop_back();
        ++report.moves_uncertified;
      }
    }
    if (kept.empty()) return;  // else next is the last certified trial, all of kept
  }
  map = std::move(next);
  index = MapIndex(map, side.area_a, side.area_b);
}

// One pass over the movable vertices of A, class by class, each class one step (with
// one_at_a_time, each vertex). The map is the one moving the vertices one by one in the
// classes' order gives, for any thread count.
void relax_side(InterSurfaceMap& map, const std::vector<bool>& fixed, const MapRelaxationOptions& options,
                MapRelaxationReport& report) {
  SideContext side;
  side.star = faces_by_vertex(map.mesh_a);
  side.area_a = surface_area(map.mesh_a.points, map.mesh_a.triangles);
  side.area_b = surface_area(map.mesh_b.points, map.mesh_b.triangles);
  MapIndex index(map, side.area_a, side.area_b);
  for (const std::vector<std::uint32_t>& vertices : independent_classes(map.mesh_a, fixed)) {
    if (!options.one_at_a_time) {
      relax_step(map, index, vertices, side, options, report);
      continue;
    }
    for (std::uint32_t v : vertices) relax_step(map, index, {v}, side, options, report);
  }
}

}  // namespace

InterSurfaceMap swap_meshes(InterSurfaceMap map) {
  std::swap(map.mesh_a, map.mesh_b);
  for (MapNode& n : map.nodes) std::swap(n.on_a, n.on_b);
  std::swap(map.cell_face_a, map.cell_face_b);
  map.has_partition = false;
  map.partition = {};
  return map;
}

MapRelaxationReport relax_map(InterSurfaceMap& map, const MapRelaxationOptions& options) {
  const Stopwatch watch;
  MapRelaxationReport report;
  map.has_partition = false;
  map.partition = {};
  report.stretch_before = map_stretch(map).symmetric;
  for (int pass = 0; pass < options.passes; ++pass) {
    relax_side(map, options.fixed_a, options, report);
    if (options.progress)
      options.progress("relaxation pass " + std::to_string(pass + 1) + ": A moved, " +
                       std::to_string(report.moves_kept) + " moves kept so far");
    map = swap_meshes(std::move(map));
    relax_side(map, options.fixed_b, options, report);
    map = swap_meshes(std::move(map));
    report.stretch_after_pass.push_back(map_stretch(map).symmetric);
    if (options.progress)
      options.progress("relaxation pass " + std::to_string(pass + 1) + ": stretch " +
                       std::to_string(report.stretch_after_pass.back()) + ", " + std::to_string(report.moves_kept) +
                       " moves kept, " + std::to_string(report.moves_uncertified) + " refused");
  }
  report.stretch_after = report.stretch_after_pass.empty() ? report.stretch_before : report.stretch_after_pass.back();
  report.seconds = watch.seconds();
  return report;
}

}  // namespace ism
