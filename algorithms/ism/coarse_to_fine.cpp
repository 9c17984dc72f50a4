#include "algorithms/ism/coarse_to_fine.h"

#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <tuple>
#include <unordered_map>

#include "algorithms/ism/path_refinement.h"
#include "algorithms/ism/piece_metric.h"
#include "algorithms/map/tile_map.h"
#include "kernel/error.h"
#include "kernel/predicates.h"
#include "kernel/run_jobs.h"
#include "kernel/stopwatch.h"

namespace ism {
namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double infinite = std::numeric_limits<double>::infinity();
using Triangle_2 = std::array<Point_2, 3>;

// ---------------------------------------------------------------------------------
// Small planar geometry in doubles (energies only; decisions are exact elsewhere).

double signed_area(const Point_2& a, const Point_2& b, const Point_2& c) {
  return 0.5 * ((b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x()));
}

// Area of the intersection of two counterclockwise triangles (Sutherland-Hodgman).
// This is the optimizer's innermost loop (most of its time), so each point's side of
// a clip edge is computed once, and the common cases (t untouched by the first edges,
// then wholly outside one or inside all) return before any clipping; every value is
// the one the plain clipping loop would compute, so the energies are bit-identical.
double overlap_area(const Triangle_2& t, const Triangle_2& clip) {
  std::array<double, 3> ex, ey;
  for (int e = 0; e < 3; ++e) {
    const Point_2 &a = clip[e], &b = clip[e == 2 ? 0 : e + 1];
    ex[e] = b.x() - a.x(), ey[e] = b.y() - a.y();
  }
  auto side = [&](int e, const Point_2& p) {
    const Point_2& a = clip[e];
    return ex[e] * (p.y() - a.y()) - ey[e] * (p.x() - a.x());
  };
  // While no edge has cut t, the polygon is t itself.
  int first = 0;
  std::array<double, 12> sides{};
  for (; first < 3; ++first) {
    for (int k = 0; k < 3; ++k) sides[k] = side(first, t[k]);
    const int inside = (sides[0] >= 0) + (sides[1] >= 0) + (sides[2] >= 0);
    if (inside == 0) return 0;
    if (inside < 3) break;
  }
  if (first == 3) return signed_area(t[0], t[1], t[2]);
  std::array<Point_2, 12> buffer_a, buffer_b;
  std::size_t n = 3;
  for (int k = 0; k < 3; ++k) buffer_a[k] = t[k];
  Point_2* in = buffer_a.data();
  Point_2* out = buffer_b.data();
  for (int e = first; e < 3 && n > 0; ++e) {
    if (e != first)
      for (std::size_t i = 0; i < n; ++i) sides[i] = side(e, in[i]);
    std::size_t m = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = i + 1 == n ? 0 : i + 1;
      const Point_2 &p = in[i], &q = in[j];
      const double sp = sides[i], sq = sides[j];
      if (sp >= 0) out[m++] = p;
      if ((sp >= 0) != (sq >= 0) && m < 12) {
        const double s = sp / (sp - sq);
        out[m++] = Point_2(p.x() + s * (q.x() - p.x()), p.y() + s * (q.y() - p.y()));
      }
    }
    std::swap(in, out);
    n = m;
  }
  double area = 0;
  for (std::size_t i = 0; i + 2 < n && n >= 3; ++i) area += signed_area(in[0], in[i + 1], in[i + 2]);
  return area;
}

// A slide tries at most this many of the other mesh's vertices on each side of its
// golden-section minimum as candidates (optimize_path_vertex).
constexpr std::size_t nearest_slide_candidates = 8;

// ---------------------------------------------------------------------------------
// A uniform grid of face ids over the chart square [-1.01, 1.01]^2, one per patch and
// side, so that a triangle finds the other mesh's triangles it overlaps.
//
// A face is listed once in every cell of its range, and remembers its index in each
// (`slots`, in the order the range is walked), so that erasing it is constant time per
// cell: distorted drawings crowd thousands of faces into one cell, where a linear search
// for the face took a seventh of the optimization's time. The lists change exactly as
// with a search (the last entry moves into the hole), so candidates come in the same
// order and the maps are the same.
class FaceGrid {
 public:
  using Range = std::array<int, 4>;
  explicit FaceGrid(int resolution = 1) : n_(resolution), cells_(static_cast<std::size_t>(n_) * n_) {}

  Range range(const Triangle_2& t) const {
    double x0 = t[0].x(), x1 = x0, y0 = t[0].y(), y1 = y0;
    for (int k = 1; k < 3; ++k) {
      x0 = std::min(x0, t[k].x()), x1 = std::max(x1, t[k].x());
      y0 = std::min(y0, t[k].y()), y1 = std::max(y1, t[k].y());
    }
    return {cell(x0), cell(x1), cell(y0), cell(y1)};
  }
  // ranges and slots are by face id, shared by the grids of one side.
  void insert(std::uint32_t face, const std::vector<Range>& ranges, std::vector<std::vector<std::uint32_t>>& slots) {
    const Range& r = ranges[face];
    std::vector<std::uint32_t>& mine = slots[face];
    mine.clear();
    for (int i = r[0]; i <= r[1]; ++i)
      for (int j = r[2]; j <= r[3]; ++j) {
        auto& list = cells_[static_cast<std::size_t>(i) * n_ + j];
        mine.push_back(static_cast<std::uint32_t>(list.size()));
        list.push_back(face);
      }
  }
  void erase(std::uint32_t face, const std::vector<Range>& ranges, std::vector<std::vector<std::uint32_t>>& slots) {
    const Range& r = ranges[face];
    std::size_t k = 0;
    for (int i = r[0]; i <= r[1]; ++i)
      for (int j = r[2]; j <= r[3]; ++j, ++k) {
        auto& list = cells_[static_cast<std::size_t>(i) * n_ + j];
        const std::uint32_t at = slots[face][k];
        const std::uint32_t moved = list.back();
        list[at] = moved;
        list.pop_back();
        if (moved != face) {  // its slot for this cell is now `at`
          const Range& q = ranges[moved];
          slots[moved][static_cast<std::size_t>((i - q[0]) * (q[3] - q[2] + 1) + (j - q[2]))] = at;
        }
      }
    slots[face].clear();
  }
  // Every face of the grid, once per cell it is in.
  template <class Visit>
  void for_each_face(Visit&& visit) const {
    for (const auto& list : cells_)
      for (const std::uint32_t f : list) visit(f);
  }
  template <class Visit>
  void query(const Range& r, Visit&& visit) const {
    for (int i = r[0]; i <= r[1]; ++i)
      for (int j = r[2]; j <= r[3]; ++j)
        for (const std::uint32_t f : cells_[static_cast<std::size_t>(i) * n_ + j]) visit(f);
  }

 private:
  int cell(double x) const {
    const int c = static_cast<int>(std::floor((x + 1.01) / 2.02 * n_));
    return std::clamp(c, 0, n_ - 1);
  }
  int n_;
  std::vector<std::vector<std::uint32_t>> cells_;
};

// ---------------------------------------------------------------------------------
// One mesh's current level drawn in the patch charts.

// carry_through_split, refused also where it would take the split's kept vertex off a
// path: a kept vertex keeps its role, so the place a drawing has for it (a chart point,
// or a fraction of its path) stays valid.
bool carry_keeping_roles(const MeshLevel& finer, const VertexSplit& split, const OriginalPaths& original,
                         LevelPartition& partition) {
  const int kept_path = partition.vertex_path[split.kept];
  return carry_through_split(finer, split, original, partition) && partition.vertex_path[split.kept] == kept_path;
}

// A piece of a face as drawn: its chart triangle and the 3D triangle it maps to.
struct Piece {
  Triangle_2 chart;
  std::array<Point_3, 3> space;
};

bool same_pieces(const std::vector<Piece>& a, const std::vector<Piece>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int k = 0; k < 3; ++k)
      if (a[i].chart[k] != b[i].chart[k] || a[i].space[k] != b[i].space[k]) return false;
  return true;
}

// An axis-aligned box in the chart.
struct Box {
  double x0 = infinite, y0 = infinite, x1 = -infinite, y1 = -infinite;
  void grow(const Point_2& p) {
    x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
  }
  void grow(const Box& b) { x0 = std::min(x0, b.x0), x1 = std::max(x1, b.x1), y0 = std::min(y0, b.y0), y1 = std::max(y1, b.y1); }
};

// Fraction f may sit strictly between fractions lo and hi of a path: as stored and as
// 1 - f, the two roundings the tile layout draws a side with (check_fractions' rule).
// These compare the very doubles the layout uses, not approximations of something
// else; whether the drawn points are strictly convex is then certified exactly.
bool strictly_between(double f, double lo, double hi) {
  return lo < f && f < hi && 1.0 - f < 1.0 - lo && 1.0 - f > 1.0 - hi;
}

// Golden-section search for the least of f on [a, b] with `evaluations` evaluations
// (at least two): the best point seen and its value.
template <class F>
std::pair<double, double> golden_section(double a, double b, int evaluations, F&& f) {
  const double ratio = 0.6180339887498949;
  double x1 = b - ratio * (b - a), x2 = a + ratio * (b - a);
  double f1 = f(x1), f2 = f(x2);
  for (int e = 2; e < evaluations; ++e) {
    if (f1 < f2) {
      b = x2, x2 = x1, f2 = f1, x1 = b - ratio * (b - a), f1 = f(x1);
    } else {
      a = x1, x1 = x2, f1 = f2, x2 = a + ratio * (b - a), f2 = f(x2);
    }
  }
  return f1 < f2 ? std::make_pair(x1, f1) : std::make_pair(x2, f2);
}

// Boxes that share no point of positive area: pieces inside them overlap in no area.
bool disjoint(const Box& a, const Box& b) { return a.x1 <= b.x0 || b.x1 <= a.x0 || a.y1 <= b.y0 || b.y1 <= a.y0; }

// What a face's drawing costs to compute and is read many times while a vertex of the
// other mesh moves: its pieces, each with its metric (none when degenerate in the
// chart), and its drawn bounds. Valid until a corner moves or the face changes.
struct DrawnFace {
  bool valid = false;
  std::uint64_t epoch = 0;  // the patch's epoch when computed
  // Counts the recomputations: a cache of what this drawing met (FaceTermCache) is
  // stale when it changed.
  std::uint64_t revision = 0;
  // The face's own chart triangle is positive (in doubles: a move that breaks this has
  // infinite energy; decisions are exact elsewhere).
  bool chart_positive = false;
  std::vector<Piece> pieces;
  std::vector<std::optional<Metric>> metrics;
  std::vector<Box> boxes;  // of the pieces
  Box box;                 // of all pieces
  Triangle_2 bounds;
};

// What depends only on a face's connectivity and its fixed (feature and path) corners:
// the other mesh's path points inserted on its boundary edges and the box of its arcs.
// Valid until the face changes or the other mesh adds a point on the patch's sides.
struct FaceBoundary {
  std::uint64_t epoch = 0;  // 0: not computed; else the patch's epoch when computed
  std::array<std::vector<std::pair<Point_2, Point_3>>, 3> inserted;
  Box arcs;
};

struct PatchFrame {
  std::array<std::uint32_t, 3> corner{};  // feature ids, counterclockwise
  std::array<std::uint32_t, 3> path{};    // side k runs from corner k to corner k + 1 along path[k]
  std::array<bool, 3> reversed{};
};

class Drawing {
 public:
  Drawing(const MeshPartition& partition, int side, const ConstrainedSimplification& simplified,
          const std::vector<PatchFrame>& frames)
      : s_(simplified), frames_(&frames), level_(level_after(simplified.pm, simplified.pm.collapses.size())) {
    const PartitionSide& part = partition.side[side];
    const std::size_t n = s_.pm.points.size();
    chart_.assign(n, Point_2(0, 0));
    fraction_.assign(n, 0.0);
    vertex_patch_.assign(n, -1);
    // The partition is this drawing's state: the base level's, carried through every
    // split by the rule of path_refinement.h (which gives back the original partition's
    // paths and patches when nothing moved them, as its tests check on every shared pair).
    original_ = original_paths(part.path_vertices, n);
    partition_ = base_level_partition(part.path_vertices, s_.face_patch, n);
    // Arc-length fractions of the tile layout, so the final tiles see the same points.
    recorded_fraction_.assign(n, 0.0);
    for (const std::vector<std::uint32_t>& chain : part.path_vertices) {
      const std::vector<double> s = arc_fractions(part.refined, chain);
      for (std::size_t k = 1; k + 1 < chain.size(); ++k) recorded_fraction_[chain[k]] = s[k];
    }
    alive_on_path_.resize(part.path_vertices.size());
    // Features never move and path vertices move along their path only: their place in
    // each chart that holds them (a feature at its corner, a path vertex at its
    // fraction of a side), computed when the fraction changes.
    fixed_position_.resize(n);
    for (std::uint32_t v = 0; v < n; ++v)
      if (level_.vertex_alive(v) && !is_patch_vertex(v)) place_on_sides(v);
    patch_epoch_.assign(frames.size(), 1);
    drawn_.resize(s_.pm.faces.size());
    boundary_.resize(s_.pm.faces.size());
    std::vector<std::size_t> patch_faces(frames.size(), 0);
    for (const int p : s_.face_patch) ++patch_faces[static_cast<std::size_t>(p)];
    for (std::size_t p = 0; p < frames.size(); ++p)
      grids_.emplace_back(std::clamp(static_cast<int>(std::sqrt(static_cast<double>(patch_faces[p]))), 1, 128));
    face_range_.assign(s_.pm.faces.size(), {0, -1, 0, -1});
    face_slots_.resize(s_.pm.faces.size());
    for (const auto& [f, corners] : level_.live_face_list()) {
      (void)corners;
      register_face(f);
      total_area_ += area_3(f);
    }
  }

  // The other mesh's drawing: its path points cut this mesh's boundary faces.
  void set_other(const Drawing* other) {
    other_ = other;
    for (std::uint64_t& e : patch_epoch_) ++e;  // what was drawn without it is stale
  }

  const MeshLevel& level() const { return level_; }
  const ConstrainedSimplification& simplified() const { return s_; }
  // Of alive vertices and faces, on the current level's partition.
  bool is_patch_vertex(std::uint32_t v) const { return s_.vertex_feature[v] < 0 && partition_.vertex_path[v] < 0; }
  int patch_of_face(std::uint32_t f) const { return partition_.face_patch[f]; }
  int patch_of_vertex(std::uint32_t v) const { return vertex_patch_[v]; }
  const Point_3& point(std::uint32_t v) const { return s_.pm.points[v]; }
  double total_area() const { return total_area_; }
  std::vector<Point_2>& charts() { return chart_; }
  const std::vector<Point_2>& charts() const { return chart_; }
  const FaceGrid& grid(int patch) const { return grids_[static_cast<std::size_t>(patch)]; }

  // Where vertex v sits in patch p's chart.
  Point_2 position(std::uint32_t v, int patch) const {
    if (is_patch_vertex(v)) return chart_[v];
    for (const auto& [q, x] : fixed_position_[v])
      if (q == patch) return x;
    throw PreconditionError(s_.vertex_feature[v] >= 0 ? "ISM: a feature is not a corner of its face's patch"
                                                      : "ISM: a path vertex is not on a side of its face's patch");
  }

  Triangle_2 chart_triangle(std::uint32_t f) const {
    const FaceCorners& c = level_.faces()[f];
    const int p = patch_of_face(f);
    return {position(c[0], p), position(c[1], p), position(c[2], p)};
  }
  std::array<Point_3, 3> space_triangle(std::uint32_t f) const {
    const FaceCorners& c = level_.faces()[f];
    return {point(c[0]), point(c[1]), point(c[2])};
  }
  double area_3(std::uint32_t f) const {
    const auto t = space_triangle(f);
    return 0.5 * std::sqrt(CGAL::cross_product(t[1] - t[0], t[2] - t[0]).squared_length());
  }

  // The chart point of a recorded place (a face of the current, coarser level).
  Point_2 place_position(const SurfacePoint& place) const {
    const auto& in_face = std::get<SurfacePoint::InFace>(place.where);
    const std::uint32_t f = static_cast<std::uint32_t>(in_face.face.idx());
    const Triangle_2 t = chart_triangle(f);
    const double w0 = in_face.weights[0], w1 = in_face.weights[1], w2 = in_face.weights[2], sum = w0 + w1 + w2;
    return {(w0 * t[0].x() + w1 * t[1].x() + w2 * t[2].x()) / sum, (w0 * t[0].y() + w1 * t[1].y() + w2 * t[2].y()) / sum};
  }

  void register_face(std::uint32_t f) {
    drawn_[f].valid = false;
    face_range_[f] = grids_[static_cast<std::size_t>(patch_of_face(f))].range(drawn_bounds(f));
    grids_[static_cast<std::size_t>(patch_of_face(f))].insert(f, face_range_, face_slots_);
  }
  void unregister_face(std::uint32_t f) {
    drawn_[f].valid = false;
    grids_[static_cast<std::size_t>(patch_of_face(f))].erase(f, face_range_, face_slots_);
    face_range_[f] = {0, -1, 0, -1};
  }

  // Applies the next vertex split; the new vertex, if a patch vertex, at its place, if a
  // path vertex, at its recorded fraction of the path edge it splits.
  // With `snap`, a path vertex that lands a hair from a vertex of the other mesh on the
  // path (split_fraction can reproduce a partner's fraction but for the last bits) is
  // put exactly on it: two points a few ulps apart on a side round to one chart point,
  // or to one 1 - s, and the tile layout could not tell them apart.
  std::uint32_t split(const VertexSplit& vs, bool snap) {
    const std::uint32_t u = vs.removed;
    // u's recorded place, on the coarser level (used if u is a patch vertex).
    const Point_2 placed = place_position(vs.place);
    for (const VertexSplit::ChangedCorner& c : vs.changed_corners) {
      unregister_face(c.face);
      total_area_ -= area_3(c.face);
    }
    level_.split(vs);
    // The split's paths and the recreated faces' patches, from connectivity alone.
    if (!carry_keeping_roles(level_, vs, original_, partition_))
      throw PreconditionError("ISM: a vertex split cannot carry the level's paths");
    if (is_patch_vertex(u)) {
      chart_[u] = placed;
      vertex_patch_[u] = patch_of_face(level_.incident_faces(u).front());
    } else {
      const std::size_t path = static_cast<std::size_t>(partition_.vertex_path[u]);
      double f = split_fraction(u);
      if (snap && other_) {
        const auto [lo, hi] = slide_range(u);
        for (const double q : other_->fractions_on_path(static_cast<std::uint32_t>(path), lo, hi))
          if (std::abs(f - q) <= 1e-9 * (hi - lo)) f = q;  // a placement choice; certified after the split
      }
      set_fraction(u, f);
      alive_on_path_[path].insert({fraction_[u], u});
    }
    // Which edges of a face lie on its patch's boundary can change only for faces
    // around the split (those that gained a corner, came back, or share an edge with them).
    for (const std::uint32_t f : level_.incident_faces(u))
      for (const std::uint32_t w : level_.faces()[f])
        for (const std::uint32_t g : level_.incident_faces(w)) {
          boundary_[g].epoch = 0;
          drawn_[g].valid = false;
        }
    for (const VertexSplit::ChangedCorner& c : vs.changed_corners) {
      register_face(c.face);
      total_area_ += area_3(c.face);
    }
    for (const VertexSplit::RemovedFace& r : vs.removed_faces) {
      register_face(r.face);
      total_area_ += area_3(r.face);
    }
    return u;
  }

  // The grids of some patches with their faces' ranges and slots: a move tried and
  // undone puts them back, so that the faces' order in the grids' lists, which orders
  // the energies' sums, is as if it had not been tried (the map then is the one the
  // move never tried gives, to the bit).
  struct GridState {
    std::vector<std::pair<int, FaceGrid>> grids;
    std::vector<std::tuple<std::uint32_t, FaceGrid::Range, std::vector<std::uint32_t>>> faces;
  };
  GridState grid_state(std::vector<int> patches) const {
    std::sort(patches.begin(), patches.end());
    patches.erase(std::unique(patches.begin(), patches.end()), patches.end());
    GridState out;
    std::vector<std::uint32_t> faces;
    for (const int p : patches) {
      out.grids.emplace_back(p, grids_[static_cast<std::size_t>(p)]);
      grids_[static_cast<std::size_t>(p)].for_each_face([&](std::uint32_t f) { faces.push_back(f); });
    }
    std::sort(faces.begin(), faces.end());
    faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
    for (const std::uint32_t f : faces) out.faces.emplace_back(f, face_range_[f], face_slots_[f]);
    return out;
  }
  void restore(const GridState& state) {
    for (const auto& [p, grid] : state.grids) grids_[static_cast<std::size_t>(p)] = grid;
    for (const auto& [f, range, slots] : state.faces) face_range_[f] = range, face_slots_[f] = slots;
  }

  // A lift of path vertex v (docs/ism.md, "Next: crossing paths at coarse levels"):
  // its path runs a -> b instead of a -> v -> b, the face (a, v, b) joins the patch of
  // v's other faces and v becomes one of that patch's vertices. What it changed, for
  // undo_lift.
  struct Lift {
    std::uint32_t v = 0, face = 0;
    std::size_t path = 0, position = 0;
    int from = -1, to = -1;  // the face's patch before and after
    double fraction = 0;
    Point_2 chart, chart_before;  // v's chart point when lifted, and its stored one before
    std::vector<std::uint32_t> redrawn;  // the faces whose drawing the lift changes
    GridState grids;                     // of the path's patches, before
  };

  // The faces whose own drawing a crossing of path vertex v (or of v onto path edge
  // (a, b)) changes: v's and those of edge (a, b) (sorted).
  std::vector<std::uint32_t> crossing_faces(std::uint32_t v, std::uint32_t a, std::uint32_t b) const {
    std::vector<std::uint32_t> out = level_.incident_faces(v);
    for (const std::uint32_t f : level_.incident_faces(a)) {
      const FaceCorners& c = level_.faces()[f];
      if (c[0] == b || c[1] == b || c[2] == b) out.push_back(f);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  // Where path vertex v would be lifted (lift_site), when it can be.
  std::optional<LiftSite> lift_site_of(std::uint32_t v) const {
    return lift_site(level_, static_cast<std::size_t>(partition_.vertex_path[v]), chain_position(v), partition_);
  }
  // The faces a lift of path vertex v changes.
  std::vector<std::uint32_t> lift_faces(std::uint32_t v) const {
    const std::vector<std::uint32_t>& chain = partition_.paths[static_cast<std::size_t>(partition_.vertex_path[v])];
    const std::size_t i = chain_position(v);
    return crossing_faces(v, chain[i - 1], chain[i + 1]);
  }

  // Lifts path vertex v when lift_path allows it (nothing otherwise), drawing it at
  // its position before the lift: the caller places it inside its new patch's chart.
  // The other mesh's faces that held v's point must then be redrawn
  // (other_changed_path_point).
  std::optional<Lift> lift(std::uint32_t v) {
    const std::optional<LiftSite> site = lift_site_of(v);
    if (!site) return std::nullopt;
    Lift l;
    l.v = v;
    l.face = site->face;
    l.path = static_cast<std::size_t>(partition_.vertex_path[v]);
    l.position = chain_position(v);
    l.from = partition_.face_patch[l.face];
    l.to = site->joins;
    l.fraction = fraction_[v];
    l.chart_before = chart_[v];
    l.chart = position(v, l.to);
    l.redrawn = lift_faces(v);
    l.grids = grid_state(patches_of(l.redrawn));
    rewire(l.redrawn, [&] {
      lift_path(level_, l.path, l.position, partition_);
      alive_on_path_[l.path].erase({l.fraction, v});
      fixed_position_[v].clear();
      vertex_patch_[v] = l.to;
      chart_[v] = l.chart;
    });
    return l;
  }

  // Undoes lift l, restoring every state it changed.
  void undo_lift(const Lift& l) {
    rewire(l.redrawn, [&] {
      std::vector<std::uint32_t>& chain = partition_.paths[l.path];
      chain.insert(chain.begin() + static_cast<std::ptrdiff_t>(l.position), l.v);
      partition_.vertex_path[l.v] = static_cast<int>(l.path);
      partition_.face_patch[l.face] = l.from;
      vertex_patch_[l.v] = -1;
      chart_[l.v] = l.chart_before;
      set_fraction(l.v, l.fraction);
      alive_on_path_[l.path].insert({l.fraction, l.v});
    });
    restore(l.grids);
  }

  // A push of a path edge (a, b) over the face (a, b, w) beside it (push_path): the path
  // runs a -> w -> b, the face joins the patch across the edge, and w, a vertex of the
  // face's patch, becomes a path vertex at `fraction`. What it changed, for undo_push.
  struct Push {
    std::uint32_t w = 0, face = 0;
    std::size_t path = 0, position = 0;  // w's entry in the chain after the push
    int from = -1;  // the face's patch before
    Point_2 chart;
    double fraction_before = 0;  // w's stored fraction before (unused while it is a patch vertex)
    std::vector<std::uint32_t> redrawn;
    GridState grids;  // of the path's patches, before
  };

  // Where path `path`'s edge from chain entry i would be pushed over the face on its
  // `left` (or right) (push_site), when it can be.
  std::optional<PushSite> push_site_of(std::size_t path, std::size_t i, bool left) const {
    return push_site(level_, s_.vertex_feature, path, i, left, partition_);
  }

  // Pushes path `path`'s edge from chain entry i over the face on its `left` (or right)
  // when push_path allows it, w then at `fraction` \pre strictly between the edge's ends.
  std::optional<Push> push(std::size_t path, std::size_t i, bool left, double fraction) {
    const std::optional<PushSite> site = push_site_of(path, i, left);
    if (!site) return std::nullopt;
    const std::vector<std::uint32_t>& chain = partition_.paths[path];
    Push p;
    p.face = site->face;
    p.w = site->vertex;
    p.path = path;
    p.position = i + 1;
    p.from = partition_.face_patch[p.face];
    p.chart = chart_[p.w];
    p.fraction_before = fraction_[p.w];
    p.redrawn = crossing_faces(p.w, chain[i], chain[i + 1]);
    p.grids = grid_state(patches_of(p.redrawn));
    rewire(p.redrawn, [&] {
      push_path(level_, s_.vertex_feature, path, i, left, partition_);
      vertex_patch_[p.w] = -1;
      set_fraction(p.w, fraction);
      alive_on_path_[path].insert({fraction, p.w});
    });
    return p;
  }

  void undo_push(const Push& p) {
    rewire(p.redrawn, [&] {
      std::vector<std::uint32_t>& chain = partition_.paths[p.path];
      alive_on_path_[p.path].erase({fraction_[p.w], p.w});
      chain.erase(chain.begin() + static_cast<std::ptrdiff_t>(p.position));
      partition_.vertex_path[p.w] = -1;
      partition_.face_patch[p.face] = p.from;
      fixed_position_[p.w].clear();
      vertex_patch_[p.w] = p.from;
      chart_[p.w] = p.chart;
      fraction_[p.w] = p.fraction_before;
    });
    restore(p.grids);
  }

  // The fraction of entry k of path p's current chain: its ends, the features, at 0 and 1.
  double fraction_at(std::size_t p, std::size_t k) const {
    const std::vector<std::uint32_t>& chain = partition_.paths[p];
    if (k == 0) return 0.0;
    if (k + 1 == chain.size()) return 1.0;
    return fraction_[chain[k]];
  }

  const LevelPartition& partition() const { return partition_; }
  const OriginalPaths& original() const { return original_; }

  // Moves patch vertex u to x, keeping the grid current.
  void move(std::uint32_t u, const Point_2& x) {
    for (const std::uint32_t f : level_.incident_faces(u)) unregister_face(f);
    chart_[u] = x;
    for (const std::uint32_t f : level_.incident_faces(u)) register_face(f);
  }

  // The fractions of the alive neighbours of path vertex u along its path (the
  // features at its ends count 0 and 1): u may slide strictly between them.
  std::pair<double, double> slide_range(std::uint32_t u) const {
    const std::size_t path = static_cast<std::size_t>(partition_.vertex_path[u]), i = chain_position(u);
    return {fraction_at(path, i - 1), fraction_at(path, i + 1)};
  }

  // Slides alive path vertex u to `fraction` of its path, keeping the grid current; the
  // other mesh's faces that hold u's point on their sides must then be redrawn
  // (redraw). \pre fraction strictly inside slide_range(u).
  void slide(std::uint32_t u, double fraction) {
    const std::size_t path = static_cast<std::size_t>(partition_.vertex_path[u]);
    for (const std::uint32_t f : level_.incident_faces(u)) unregister_face(f);
    alive_on_path_[path].erase({fraction_[u], u});
    set_fraction(u, fraction);
    alive_on_path_[path].insert({fraction_[u], u});
    // The fractions of the face's path edges changed: its boundary is recomputed.
    for (const std::uint32_t f : level_.incident_faces(u)) boundary_[f].epoch = 0;
    for (const std::uint32_t f : level_.incident_faces(u)) register_face(f);
  }
  double fraction(std::uint32_t v) const { return fraction_[v]; }

  // The other mesh's path points on the sides of these faces moved: they are drawn
  // anew when next read.
  void redraw(const std::vector<std::uint32_t>& faces) {
    for (const std::uint32_t f : faces) {
      boundary_[f].epoch = 0;
      drawn_[f].valid = false;
    }
  }

  // The alive faces with an edge on `path` whose fractions span a point of [lo, hi],
  // sorted: those whose drawing changes while a point of the other mesh moves along
  // the path inside [lo, hi]. Empty when this mesh has no alive vertex on the path
  // (then the faces are not found from it).
  std::vector<std::uint32_t> faces_along_path(std::uint32_t path, double lo, double hi) const {
    const auto& points = alive_on_path_[path];
    std::vector<std::uint32_t> near;
    auto it = points.lower_bound({lo, 0u});
    if (it != points.begin()) near.push_back(std::prev(it)->second);
    for (; it != points.end() && it->first <= hi; ++it) near.push_back(it->second);
    if (it != points.end()) near.push_back(it->second);
    std::vector<std::uint32_t> out;
    for (const std::uint32_t v : near)
      for (const std::uint32_t f : level_.incident_faces(v)) {
        const FaceCorners& c = level_.faces()[f];
        for (int k = 0; k < 3; ++k) {
          const auto ends = boundary_edge_fractions(c[k], c[(k + 1) % 3], f, patch_of_face(f));
          if (!ends) continue;
          const auto& [side, fa, fb] = *ends;
          const PatchFrame& frame = (*frames_)[static_cast<std::size_t>(patch_of_face(f))];
          if (frame.path[side] != path) continue;
          const double pa = frame.reversed[side] ? 1.0 - fa : fa, pb = frame.reversed[side] ? 1.0 - fb : fb;
          if (std::max(pa, pb) >= lo && std::min(pa, pb) <= hi) out.push_back(f);
        }
      }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  // The fractions of this mesh's alive vertices on `path` strictly inside (lo, hi).
  std::vector<double> fractions_on_path(std::uint32_t path, double lo, double hi) const {
    std::vector<double> out;
    const auto& points = alive_on_path_[path];
    for (auto it = points.upper_bound({lo, 0xffffffffu}); it != points.end() && it->first < hi; ++it)
      out.push_back(it->first);
    return out;
  }

  // By path: the fraction of every vertex of its current chain (PathFractions).
  std::vector<std::vector<double>> path_fractions() const {
    std::vector<std::vector<double>> out(partition_.paths.size());
    for (std::size_t p = 0; p < partition_.paths.size(); ++p)
      for (std::size_t k = 0; k < partition_.paths[p].size(); ++k) out[p].push_back(fraction_at(p, k));
    return out;
  }

  // The face as the tile layout will draw it: its triangle, and where an edge lies on
  // the patch boundary, the other mesh's path points on the arc between its ends
  // (tile_map inserts them the same way: a fan from the opposite corner when one edge
  // has points, from the face's centre when several do).
  std::vector<Piece> pieces(std::uint32_t f) const {
    const auto& inserted = boundary(f).inserted;
    int sides_with_points = 0, the_side = -1;
    for (int k = 0; k < 3; ++k)
      if (!inserted[k].empty()) ++sides_with_points, the_side = k;
    const Triangle_2 t = chart_triangle(f);
    const std::array<Point_3, 3> x = space_triangle(f);
    if (sides_with_points == 0) return {Piece{t, x}};
    std::vector<std::pair<Point_2, Point_3>> polygon;
    for (int k = 0; k < 3; ++k) {
      polygon.emplace_back(t[k], x[k]);
      polygon.insert(polygon.end(), inserted[k].begin(), inserted[k].end());
    }
    std::vector<Piece> out;
    if (sides_with_points == 1) {
      // Fan from the corner opposite the side with points.
      const int apex = (the_side + 2) % 3;
      const std::size_t a = static_cast<std::size_t>(
          std::find_if(polygon.begin(), polygon.end(), [&](const auto& q) { return q.first == t[apex]; }) - polygon.begin());
      for (std::size_t j = 1; j + 1 < polygon.size(); ++j) {
        const auto& p = polygon[(a + j) % polygon.size()];
        const auto& q = polygon[(a + j + 1) % polygon.size()];
        out.push_back({{t[apex], p.first, q.first}, {x[apex], p.second, q.second}});
      }
      return out;
    }
    double cx = 0, cy = 0;
    for (const auto& q : polygon) cx += q.first.x(), cy += q.first.y();
    const Point_2 centre(cx / static_cast<double>(polygon.size()), cy / static_cast<double>(polygon.size()));
    const Point_3 middle = CGAL::centroid(x[0], x[1], x[2]);
    for (std::size_t j = 0; j < polygon.size(); ++j) {
      const auto& p = polygon[j];
      const auto& q = polygon[(j + 1) % polygon.size()];
      out.push_back({{centre, p.first, q.first}, {middle, p.second, q.second}});
    }
    return out;
  }

  // A box that holds the face as drawn, whatever points the other mesh inserts: the
  // triangle and, for a boundary edge, the arc between its ends.
  Triangle_2 drawn_bounds(std::uint32_t f) const {
    Box box = boundary(f).arcs;
    for (const Point_2& p : chart_triangle(f)) box.grow(p);
    return {Point_2(box.x0, box.y0), Point_2(box.x1, box.y0), Point_2(box.x1, box.y1)};
  }

  // The face's pieces with their metrics and its bounds, computed once per position.
  const DrawnFace& drawn(std::uint32_t f) const {
    DrawnFace& d = drawn_[f];
    const std::uint64_t epoch = patch_epoch_[static_cast<std::size_t>(patch_of_face(f))];
    if (d.valid && d.epoch == epoch) return d;
    d.epoch = epoch;
    ++d.revision;
    const Triangle_2 t = chart_triangle(f);
    d.chart_positive = signed_area(t[0], t[1], t[2]) > 0;
    d.pieces = pieces(f);
    d.metrics.clear();
    d.boxes.clear();
    d.box = Box{};
    for (const Piece& p : d.pieces) {
      d.metrics.push_back(metric_of(p.chart, p.space));
      Box b;
      for (const Point_2& x : p.chart) b.grow(x);
      d.boxes.push_back(b);
      d.box.grow(b);
    }
    d.bounds = drawn_bounds(f);
    d.valid = true;
    return d;
  }

  // The other mesh added (or removed) a point at `fraction` of path `path`: the faces whose edge on
  // the path spans it are drawn anew when next read (only they insert it). When this
  // mesh has no vertex on the path yet, those faces are not found from the path, and
  // every face of the patches it bounds is. Redrawing every face of both patches at
  // each added point instead (as before) gave the same drawings at a cost that grew
  // with the patches: two thirds of pyramid / Eiffel's level 8.
  void other_changed_path_point(std::uint32_t path, double fraction) {
    if (!alive_on_path_[path].empty()) {
      redraw(faces_along_path(path, fraction, fraction));
      return;
    }
    for (std::size_t p = 0; p < frames_->size(); ++p)
      for (int k = 0; k < 3; ++k)
        if ((*frames_)[p].path[k] == path) ++patch_epoch_[p];
  }
  int vertex_path(std::uint32_t v) const { return partition_.vertex_path[v]; }

 private:
  const FaceBoundary& boundary(std::uint32_t f) const {
    FaceBoundary& b = boundary_[f];
    const int patch = patch_of_face(f);
    const std::uint64_t epoch = patch_epoch_[static_cast<std::size_t>(patch)];
    if (b.epoch == epoch) return b;
    const FaceCorners& c = level_.faces()[f];
    b.arcs = Box{};
    for (int k = 0; k < 3; ++k) {
      b.inserted[k] = boundary_points(c[k], c[(k + 1) % 3], f, patch);
      const auto ends = boundary_edge_fractions(c[k], c[(k + 1) % 3], f, patch);
      if (!ends) continue;
      const auto& [side, from, to] = *ends;
      for (int j = 1; j < 8; ++j) {
        const double q = from + (to - from) * j / 8.0;
        // Chords of an eighth of the arc and the arc's bulge: 1 / cos(pi / 24) < 1.01.
        const Point_2 x = on_circle(side, q);
        b.arcs.grow(Point_2(x.x() * 1.01, x.y() * 1.01));
      }
    }
    b.epoch = epoch;
    return b;
  }

  std::vector<int> patches_of(const std::vector<std::uint32_t>& faces) const {
    std::vector<int> out;
    for (const std::uint32_t f : faces) out.push_back(partition_.face_patch[f]);
    return out;
  }

  // Applies `change` to the partition of `faces` (a move's): they leave the grids of
  // the patches they were in and enter those they are in after, drawn anew.
  template <class Change>
  void rewire(const std::vector<std::uint32_t>& faces, Change&& change) {
    for (const std::uint32_t f : faces) unregister_face(f);
    change();
    for (const std::uint32_t f : faces) boundary_[f].epoch = 0;
    for (const std::uint32_t f : faces) register_face(f);
  }

  // When edge (a, b) of face f lies on patch `patch`'s boundary (a path edge): the side
  // of the patch and the fractions along that side of a and b.
  std::optional<std::tuple<int, double, double>> boundary_edge_fractions(std::uint32_t a, std::uint32_t b,
                                                                         std::uint32_t f, int patch) const {
    if (is_patch_vertex(a) || is_patch_vertex(b)) return std::nullopt;
    // A boundary edge of the patch has no other face of this patch.
    for (const std::uint32_t g : level_.incident_faces(a)) {
      if (g == f || patch_of_face(g) != patch) continue;
      const FaceCorners& c = level_.faces()[g];
      if (c[0] == b || c[1] == b || c[2] == b) return std::nullopt;
    }
    const int path = partition_.vertex_path[a] >= 0 ? partition_.vertex_path[a] : partition_.vertex_path[b];
    const PatchFrame& frame = (*frames_)[static_cast<std::size_t>(patch)];
    for (int k = 0; k < 3; ++k) {
      if (path >= 0 && frame.path[k] != static_cast<std::uint32_t>(path)) continue;
      // Both ends on side k: fractions along the side (corner k at 0, corner k + 1 at 1).
      const auto fa = fraction_on_side(a, b, k, frame), fb = fraction_on_side(b, a, k, frame);
      if (fa && fb) return std::make_tuple(k, *fa, *fb);
    }
    return std::nullopt;
  }

  // The fraction along side k of patch frame of vertex v, an end of a boundary edge
  // whose other end is w; nothing when v is not on that side.
  std::optional<double> fraction_on_side(std::uint32_t v, std::uint32_t w, int k, const PatchFrame& frame) const {
    if (partition_.vertex_path[v] >= 0) {
      if (frame.path[k] != static_cast<std::uint32_t>(partition_.vertex_path[v])) return std::nullopt;
      return frame.reversed[k] ? 1.0 - fraction_[v] : fraction_[v];
    }
    const int feature = s_.vertex_feature[v];
    if (feature < 0) return std::nullopt;
    const bool at_start = frame.corner[k] == static_cast<std::uint32_t>(feature);
    const bool at_end = frame.corner[(k + 1) % 3] == static_cast<std::uint32_t>(feature);
    if (at_start && !at_end) return 0.0;
    if (at_end && !at_start) return 1.0;
    if (!at_start && !at_end) return std::nullopt;
    // A loop side (both corners this feature): decided by the other end.
    const std::optional<double> other = partition_.vertex_path[w] >= 0 ? fraction_on_side(w, v, k, frame) : std::nullopt;
    return other && *other > 0.5 ? 1.0 : 0.0;
  }

  // The other mesh's alive path points strictly between the ends of boundary edge
  // (a, b) of face f, in order from a to b, with their chart point and their 3D point
  // on this mesh's edge at the same fraction of the path.
  std::vector<std::pair<Point_2, Point_3>> boundary_points(std::uint32_t a, std::uint32_t b, std::uint32_t f,
                                                           int patch) const {
    std::vector<std::pair<Point_2, Point_3>> out;
    if (!other_) return out;
    const auto ends = boundary_edge_fractions(a, b, f, patch);
    if (!ends) return out;
    const auto& [k, fa, fb] = *ends;
    const PatchFrame& frame = (*frames_)[static_cast<std::size_t>(patch)];
    // Fractions along the path (from `from`), where the other mesh keeps its points.
    const double pa = frame.reversed[k] ? 1.0 - fa : fa, pb = frame.reversed[k] ? 1.0 - fb : fb;
    const double lo = std::min(pa, pb), hi = std::max(pa, pb);
    const auto& points = other_->alive_on_path_[frame.path[k]];
    for (auto it = points.upper_bound({lo, 0xffffffffu}); it != points.end() && it->first < hi; ++it) {
      const double q = it->first;
      const double lambda = (q - pa) / (pb - pa);
      const Point_3 &x = point(a), &y = point(b);
      out.emplace_back(on_circle(k, frame.reversed[k] ? 1.0 - q : q),
                       Point_3(x.x() + lambda * (y.x() - x.x()), x.y() + lambda * (y.y() - x.y()),
                               x.z() + lambda * (y.z() - x.z())));
    }
    if (pa > pb) std::reverse(out.begin(), out.end());
    return out;
  }

  static Point_2 on_circle(int k, double fraction) { return tile_boundary_point(static_cast<std::size_t>(k), fraction, 3); }

  // Where alive path vertex u is in its path's current chain (inside it: never an end).
  std::size_t chain_position(std::uint32_t u) const {
    const std::vector<std::uint32_t>& chain = partition_.paths[static_cast<std::size_t>(partition_.vertex_path[u])];
    return static_cast<std::size_t>(std::find(chain.begin() + 1, chain.end() - 1, u) - chain.begin());
  }

  void set_fraction(std::uint32_t v, double fraction) {
    fraction_[v] = fraction;
    place_on_sides(v);
  }

  // Where feature or path vertex v sits in each chart that holds it.
  void place_on_sides(std::uint32_t v) {
    fixed_position_[v].clear();
    for (std::size_t p = 0; p < frames_->size(); ++p)
      for (int k = 0; k < 3; ++k) {
        const PatchFrame& frame = (*frames_)[p];
        if (s_.vertex_feature[v] >= 0 && frame.corner[k] == static_cast<std::uint32_t>(s_.vertex_feature[v])) {
          fixed_position_[v].emplace_back(static_cast<int>(p), on_circle(k, 0.0));
          break;
        }
        if (partition_.vertex_path[v] >= 0 && frame.path[k] == static_cast<std::uint32_t>(partition_.vertex_path[v])) {
          fixed_position_[v].emplace_back(static_cast<int>(p), on_circle(k, frame.reversed[k] ? 1.0 - fraction_[v] : fraction_[v]));
          break;
        }
      }
  }

  // Where a split puts path vertex u (not yet alive) between its alive neighbours: at
  // its recorded arc-length fraction while they sit at theirs (so a map without slides
  // is the tile layout's), else at the same proportion of the edge they now span, as the
  // seed places a new vertex from its recorded place on the coarser edge.
  double split_fraction(std::uint32_t u) const {
    const std::size_t path = static_cast<std::size_t>(partition_.vertex_path[u]), i = chain_position(u);
    const std::vector<std::uint32_t>& chain = partition_.paths[path];
    // A recorded fraction is known for the features and the vertices the partition
    // traced on this path.
    const auto recorded = [&](std::size_t k) -> std::optional<double> {
      if (k == 0) return 0.0;
      if (k + 1 == chain.size()) return 1.0;
      if (original_.vertex_path[chain[k]] != static_cast<int>(path)) return std::nullopt;
      return recorded_fraction_[chain[k]];
    };
    const double fa = fraction_at(path, i - 1), fb = fraction_at(path, i + 1);
    const std::optional<double> ra = recorded(i - 1), rb = recorded(i + 1), ru = recorded(i);
    if (ra && rb && ru) {
      if (fa == *ra && fb == *rb) return *ru;
      const double lambda = (*ru - *ra) / (*rb - *ra), f = fa + lambda * (fb - fa);
      if (strictly_between(f, fa, fb)) return f;
    }
    const double middle = fa + 0.5 * (fb - fa);
    if (strictly_between(middle, fa, fb)) return middle;
    throw PreconditionError("ISM: no room on a path for a split between two fractions");
  }

  const ConstrainedSimplification& s_;
  const std::vector<PatchFrame>* frames_;
  MeshLevel level_;
  std::vector<Point_2> chart_;
  std::vector<double> fraction_;
  std::vector<int> vertex_patch_;  // by alive patch vertex
  std::vector<FaceGrid> grids_;
  std::vector<FaceGrid::Range> face_range_;
  std::vector<std::vector<std::uint32_t>> face_slots_;  // by face: its index in each cell of its range
  std::vector<std::set<std::pair<double, std::uint32_t>>> alive_on_path_;  // by path: (fraction, vertex)
  LevelPartition partition_;                                              // the current level's
  OriginalPaths original_;                                                // the partition's, for the splits' choices
  std::vector<double> recorded_fraction_;  // by vertex the partition traced on a path: its arc-length fraction
  std::vector<std::vector<std::pair<int, Point_2>>> fixed_position_;  // by vertex: (patch, chart point)
  std::vector<std::uint64_t> patch_epoch_;                           // by patch: bumped by the other's path points
  mutable std::vector<DrawnFace> drawn_;                             // by face
  mutable std::vector<FaceBoundary> boundary_;                       // by face
  const Drawing* other_ = nullptr;
  double total_area_ = 0;
};

// ---------------------------------------------------------------------------------

// What a face's energy was made of when last evaluated, for the evaluations of one
// slide (CoarseToFine::add_face_energy): its pieces, and per face of the other mesh it
// met (with that drawing's revision) the cells in the order the sum added them.
struct FaceTermCache {
  struct Cell {
    std::uint32_t piece, theirs;  // piece of this face, piece of the face met
    double area, value;
  };
  struct Met {
    std::uint64_t revision = 0;  // never a drawing's (revisions start at 1): new entries are unknown
    std::vector<Cell> cells;
  };
  std::vector<Piece> pieces;
  std::vector<char> had_metric;  // by piece
  std::unordered_map<std::uint32_t, Met> met;
};

class CoarseToFine {
 public:
  CoarseToFine(const MeshPartition& partition, const std::array<ConstrainedSimplification, 2>& simplified,
               const CoarseToFineOptions& options, bool optimize)
      : partition_(partition), simplified_(simplified), options_(options), optimize_(optimize) {

    if (options.cross_paths && !options.slide_path_vertices)
      throw PreconditionError("ISM: crossing paths needs path vertices that slide (a pushed vertex slides along its path)");
    for (const PartitionPatch& patch : partition.patches) {
      if (patch.sides.size() != 3 || patch.corners.size() != 3)
        throw PreconditionError("ISM: every patch must be a triangle (" + std::to_string(patch.sides.size()) + " sides)");
      PatchFrame frame;
      for (int k = 0; k < 3; ++k) {
        frame.corner[k] = patch.corners[k];
        frame.path[k] = patch.sides[k].path;
        frame.reversed[k] = patch.sides[k].reversed;
      }
      if (frame.corner[0] == frame.corner[1] || frame.corner[1] == frame.corner[2] || frame.corner[0] == frame.corner[2])
        throw PreconditionError("ISM: a patch touches one feature twice; give more features");
      frames_.push_back(frame);
    }
    for (int s = 0; s < 2; ++s) {
      if (!simplified[s].reached_base) throw PreconditionError("ISM: the simplification did not reach the base mesh");
      drawing_[s].emplace(partition, s, simplified[s], frames_);
    }
    drawing_[0]->set_other(&*drawing_[1]);
    drawing_[1]->set_other(&*drawing_[0]);
    stamp_.assign(2, {});
    for (int s = 0; s < 2; ++s) stamp_[s].assign(simplified[s].pm.faces.size(), 0);
    query_.assign(frames_.size(), 0);
    colour_paths();
  }

  CoarseToFineResult run() {
    std::array<std::size_t, 2>& next = next_;  // by side: the collapses not yet undone
    next = {simplified_[0].pm.collapses.size(), simplified_[1].pm.collapses.size()};
    const std::array<std::size_t, 2> total = next;
    std::size_t milestone = live_vertices();
    CoarseToFineLevel level;
    while (next[0] > 0 || next[1] > 0) {
      // Interleave by progress: the side with the smaller fraction done splits next
      // (ties to A), compared exactly in integers.
      const std::size_t done0 = total[0] - next[0], done1 = total[1] - next[1];
      const int side = next[1] == 0 || (next[0] > 0 && done0 * std::max<std::size_t>(total[1], 1) <=
                                                          done1 * std::max<std::size_t>(total[0], 1))
                           ? 0
                           : 1;
      split(side, simplified_[side].pm.collapses[--next[side]], level);
      report_if_quiet([&] {
        return level_name() + ": " + std::to_string(level.splits) +
               " splits so far, " + std::to_string(live_vertices()) + " of the level's " +
               std::to_string(2 * milestone) + " vertices";
      });
      if (live_vertices() >= 2 * milestone && (next[0] > 0 || next[1] > 0)) {
        finish_level(level, 1, false);
        milestone = live_vertices();
      }
    }
    finish_level(level, options_.final_sweeps, true);
    CoarseToFineResult& out = result_;
    for (const CoarseToFineLevel& l : out.levels) {
      out.splits += l.splits;
      out.moves_accepted += l.moves_accepted;
      out.moves_rejected += l.moves_rejected;
      out.steps_certified += l.steps_certified;
      out.certification_failures += l.certification_failures;
      out.repairs += l.repairs;
      out.path_moves_accepted += l.path_moves_accepted;
      out.crossings_accepted += l.crossings_accepted;
    }
    for (int s = 0; s < 2; ++s) {
      out.chart[s] = drawing_[s]->charts();
      out.path_fractions[s] = drawing_[s]->path_fractions();
      out.path_vertices[s] = drawing_[s]->partition().paths;
      out.face_patch[s] = drawing_[s]->partition().face_patch;
    }
    out.stretch_final = stretch();
    if (!optimize_) out.stretch_unoptimized = out.stretch_final;
    return std::move(out);
  }

 private:
  std::size_t live_vertices() const { return drawing_[0]->level().live_vertices() + drawing_[1]->level().live_vertices(); }

  void report(const std::string& line) const {
    if (options_.progress) options_.progress(line);
    since_report_.restart();
  }
  // The current level in progress lines (levels count from 0, the base meshes).
  std::string level_name() const { return "level " + std::to_string(result_.levels.size()); }
  // A line from `what` when nothing was reported for half a minute (slow levels of very
  // distorted pairs take many minutes), for the optimizing run only.
  template <class What>
  void report_if_quiet(What&& what) const {
    if (optimize_ && options_.progress && since_report_.seconds() >= 30) report(what());
  }

  // Exact certification of triangles through the validation layer.
  bool certify(const std::vector<Triangle_2>& triangles, CoarseToFineLevel& level) {
    if (!options_.certify_region) return true;
    ++level.steps_certified;
    if (options_.certify_region(triangles)) return true;
    ++level.certification_failures;
    return false;
  }

  std::vector<Triangle_2> star_triangles(int side, std::uint32_t u) const {
    std::vector<Triangle_2> out;
    for (const std::uint32_t f : drawing_[side]->level().incident_faces(u)) out.push_back(drawing_[side]->chart_triangle(f));
    return out;
  }

  static bool positive_exactly(const std::vector<Triangle_2>& triangles) {
    for (const Triangle_2& t : triangles)
      if (orientation_2(t[0], t[1], t[2]) != Orientation::positive) return false;
    return true;
  }

  // A split is always made valid: placement, then kernel search, then re-embedding.
  void split(int side, const VertexSplit& vs, CoarseToFineLevel& level) {
    Drawing& d = *drawing_[side];
    const std::uint32_t u = d.split(vs, options_.slide_path_vertices);
    if (d.vertex_path(u) >= 0)
      drawing_[1 - side]->other_changed_path_point(static_cast<std::uint32_t>(d.vertex_path(u)), d.fraction(u));
    ++level.splits;
    if (!valid_star(side, u, level)) {
      ++level.repairs;
      bool repaired = false;
      if (d.is_patch_vertex(u)) {
        if (const std::optional<Point_2> x = kernel_point(side, u)) {
          const Point_2 before = d.charts()[u];
          d.move(u, *x);
          repaired = valid_star(side, u, level);
          if (!repaired) d.move(u, before);
        }
      }
      // A path vertex may slide instead: the first fraction, from the middle of its
      // range outwards, where its faces in both charts are valid.
      if (!repaired && d.vertex_path(u) >= 0 && options_.slide_path_vertices) repaired = slide_into_place(side, u, level);
      // Then a growing neighbourhood re-embedded with the rest of its patch fixed (the
      // neighbourhood of a path vertex, in each of its two patches).
      std::vector<std::uint32_t> region = patch_neighbours(side, {u});
      for (int rings = 1; !repaired && rings <= 8 && !region.empty(); ++rings) {
        if (d.is_patch_vertex(u)) region.push_back(u);
        std::sort(region.begin(), region.end());
        region.erase(std::unique(region.begin(), region.end()), region.end());
        // Only vertices of one patch move together.
        std::vector<int> patches;
        for (const std::uint32_t v : region) patches.push_back(d.patch_of_vertex(v));
        std::sort(patches.begin(), patches.end());
        patches.erase(std::unique(patches.begin(), patches.end()), patches.end());
        for (const int patch : patches) {
          std::vector<std::uint32_t> same;
          for (const std::uint32_t v : region)
            if (d.patch_of_vertex(v) == patch) same.push_back(v);
          tutte_patch(side, patch, Weights::mean_value, level, &same);
        }
        repaired = valid_star(side, u, level);
        region = patch_neighbours(side, region, region);
      }
      if (!repaired) {
        std::vector<int> patches;
        for (const std::uint32_t f : d.level().incident_faces(u)) patches.push_back(d.patch_of_face(f));
        std::sort(patches.begin(), patches.end());
        patches.erase(std::unique(patches.begin(), patches.end()), patches.end());
        for (const int p : patches) {
          reembed_patch(side, p, level);
          // A whole patch moved: relax it on both meshes before going on.
          if (optimize_)
            for (int pass = 0; pass < 3; ++pass) sweep_patch(p, level);
        }
      }
    }
    if (!optimize_) return;
    // A new path vertex is not slid here: until its partner on the other mesh is split
    // too the two levels differ, and a slide made then is a drift the later passes do
    // not fully undo (a mesh mapped onto itself ended at stretch 1.00006 instead of the
    // identity; cat/horse from 6 landmarks gained 3 % of stretch from it).
    if (d.is_patch_vertex(u)) optimize_vertex(side, u, level);
    // Then its neighbours. A path vertex appears at its final place on the chart's
    // boundary, possibly far from the vertex it was collapsed into: its faces can be
    // badly shaped, so its two-ring is relaxed twice.
    const bool on_path = !d.is_patch_vertex(u);
    std::vector<std::uint32_t> ring = patch_neighbours(side, {u});
    if (on_path) ring = patch_neighbours(side, ring, ring);
    for (int pass = 0; pass < (on_path ? 2 : 1); ++pass)
      for (const std::uint32_t w : ring) optimize_vertex(side, w, level, options_.neighbour_directions);
  }

  // The patch vertices adjacent to `from`, with `also` (sorted, unique).
  std::vector<std::uint32_t> patch_neighbours(int side, const std::vector<std::uint32_t>& from,
                                              const std::vector<std::uint32_t>& also = {}) const {
    const Drawing& d = *drawing_[side];
    std::vector<std::uint32_t> out = also;
    for (const std::uint32_t v : from)
      for (const std::uint32_t f : d.level().incident_faces(v))
        for (const std::uint32_t w : d.level().faces()[f])
          if (w != v && d.is_patch_vertex(w)) out.push_back(w);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  bool valid_star(int side, std::uint32_t u, CoarseToFineLevel& level) {
    const std::vector<Triangle_2> star = star_triangles(side, u);
    // The placement of a split is always decided exactly; through the validation
    // layer when every step is certified.
    if (options_.validate == IsmValidation::every_step && options_.certify_region) return certify(star, level);
    return positive_exactly(star);
  }

  // The one-ring of patch vertex u, counterclockwise, as chart points.
  std::vector<Point_2> ring_polygon(int side, std::uint32_t u) const {
    const Drawing& d = *drawing_[side];
    std::vector<std::pair<std::uint32_t, std::uint32_t>> arcs;
    for (const std::uint32_t f : d.level().incident_faces(u)) {
      const FaceCorners& c = d.level().faces()[f];
      for (int k = 0; k < 3; ++k)
        if (c[k] == u) arcs.emplace_back(c[(k + 1) % 3], c[(k + 2) % 3]);
    }
    std::sort(arcs.begin(), arcs.end());
    std::vector<Point_2> out;
    if (arcs.empty()) return out;
    const int patch = d.patch_of_vertex(u);
    std::uint32_t at = arcs.front().first;
    for (std::size_t guard = 0; guard < arcs.size(); ++guard) {
      out.push_back(d.position(at, patch));
      const auto it = std::lower_bound(arcs.begin(), arcs.end(), std::make_pair(at, 0u));
      if (it == arcs.end() || it->first != at) return {};
      at = it->second;
    }
    return out;
  }

  // A point of the kernel of u's one-ring (the mean of the kernel polygon's corners),
  // computed in doubles; the caller certifies it.
  std::optional<Point_2> kernel_point(int side, std::uint32_t u) const {
    const std::vector<Point_2> ring = ring_polygon(side, u);
    if (ring.size() < 3) return std::nullopt;
    std::vector<Point_2> poly{{-2, -2}, {2, -2}, {2, 2}, {-2, 2}};
    for (std::size_t i = 0; i < ring.size() && !poly.empty(); ++i) {
      const Point_2 &a = ring[i], &b = ring[(i + 1) % ring.size()];
      std::vector<Point_2> next;
      for (std::size_t k = 0; k < poly.size(); ++k) {
        const Point_2 &p = poly[k], &q = poly[(k + 1) % poly.size()];
        const double sp = signed_area(a, b, p), sq = signed_area(a, b, q);
        if (sp > 0) next.push_back(p);
        if ((sp > 0) != (sq > 0)) {
          const double t = sp / (sp - sq);
          next.emplace_back(p.x() + t * (q.x() - p.x()), p.y() + t * (q.y() - p.y()));
        }
      }
      poly = std::move(next);
    }
    if (poly.size() < 3) return std::nullopt;
    double x = 0, y = 0;
    for (const Point_2& p : poly) x += p.x(), y += p.y();
    return Point_2(x / static_cast<double>(poly.size()), y / static_cast<double>(poly.size()));
  }

  // Tutte's embedding of patch p's current level with the boundary fixed on the convex
  // chart polygon and convex-combination weights: uniform, or Floater's mean-value
  // weights of the 3D one-rings (positive, so still a valid embedding in exact
  // arithmetic, and shape-preserving). Certified after rounding; on failure the old
  // positions are restored and false returned.
  enum class Weights { uniform, mean_value };
  // With `region` set, only those patch vertices move (the rest of the patch stays
  // fixed around them: not guaranteed valid, so it is tried first and certified).
  bool tutte_patch(int side, int patch, Weights weights, CoarseToFineLevel& level,
                   const std::vector<std::uint32_t>* region = nullptr) {
    Drawing& d = *drawing_[side];
    std::vector<std::uint32_t> faces, inner;
    if (region) {
      inner = *region;
      for (const std::uint32_t v : inner)
        for (const std::uint32_t f : d.level().incident_faces(v)) faces.push_back(f);
      std::sort(faces.begin(), faces.end());
      faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
    } else {
      for (const auto& [f, corners] : d.level().live_face_list()) {
        if (d.patch_of_face(f) != patch) continue;
        faces.push_back(f);
        for (const std::uint32_t v : corners)
          if (d.is_patch_vertex(v)) inner.push_back(v);
      }
    }
    std::sort(inner.begin(), inner.end());
    inner.erase(std::unique(inner.begin(), inner.end()), inner.end());
    if (inner.empty()) return true;
    std::vector<long> index(d.charts().size(), -1);
    for (std::size_t i = 0; i < inner.size(); ++i) index[inner[i]] = static_cast<long>(i);
    const long n = static_cast<long>(inner.size());
    // Weight of each directed edge i -> j: summed over the faces holding both.
    std::vector<std::vector<std::pair<std::uint32_t, double>>> row(inner.size());
    for (const std::uint32_t f : faces) {
      const FaceCorners& c = d.level().faces()[f];
      for (int k = 0; k < 3; ++k) {
        if (index[c[k]] < 0) continue;
        const std::uint32_t i = c[k], j = c[(k + 1) % 3], l = c[(k + 2) % 3];
        if (weights == Weights::uniform) {
          // Each neighbour is met in two faces: half a unit each.
          row[static_cast<std::size_t>(index[i])].emplace_back(j, 0.5);
          row[static_cast<std::size_t>(index[i])].emplace_back(l, 0.5);
          continue;
        }
        // Mean value: the angle at i in this face contributes tan(angle / 2) / |x_i x_w|
        // to both of its edges (i, j) and (i, l).
        const Vector_3 e1 = d.point(j) - d.point(i), e2 = d.point(l) - d.point(i);
        const double l1 = std::sqrt(e1.squared_length()), l2 = std::sqrt(e2.squared_length());
        const double angle = std::atan2(std::sqrt(CGAL::cross_product(e1, e2).squared_length()), e1 * e2);
        const double t = std::tan(angle / 2);
        if (l1 > 0) row[static_cast<std::size_t>(index[i])].emplace_back(j, t / l1);
        if (l2 > 0) row[static_cast<std::size_t>(index[i])].emplace_back(l, t / l2);
      }
    }
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::VectorXd bx = Eigen::VectorXd::Zero(n), by = Eigen::VectorXd::Zero(n);
    for (long i = 0; i < n; ++i) {
      double total = 0;
      for (const auto& [w, weight] : row[static_cast<std::size_t>(i)]) {
        if (!(weight > 0) || !std::isfinite(weight)) continue;
        total += weight;
        if (index[w] >= 0) {
          entries.emplace_back(i, index[w], -weight);
        } else {
          const Point_2 p = d.position(w, patch);
          bx[i] += weight * p.x();
          by[i] += weight * p.y();
        }
      }
      entries.emplace_back(i, i, total > 0 ? total : 1.0);
    }
    Eigen::SparseMatrix<double> matrix(n, n);
    matrix.setFromTriplets(entries.begin(), entries.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> solver;
    solver.compute(matrix);
    if (solver.info() != Eigen::Success) return false;
    const Eigen::VectorXd x = solver.solve(bx), y = solver.solve(by);
    if (solver.info() != Eigen::Success) return false;
    std::vector<Point_2> before;
    for (const std::uint32_t v : inner) before.push_back(d.charts()[v]);
    for (const std::uint32_t f : faces) d.unregister_face(f);
    for (long i = 0; i < n; ++i) d.charts()[inner[static_cast<std::size_t>(i)]] = Point_2(x[i], y[i]);
    for (const std::uint32_t f : faces) d.register_face(f);
    std::vector<Triangle_2> triangles;
    for (const std::uint32_t f : faces) triangles.push_back(d.chart_triangle(f));
    const bool ok = options_.certify_region ? certify(triangles, level) : positive_exactly(triangles);
    if (ok) return true;
    for (const std::uint32_t f : faces) d.unregister_face(f);
    for (std::size_t i = 0; i < inner.size(); ++i) d.charts()[inner[i]] = before[i];
    for (const std::uint32_t f : faces) d.register_face(f);
    return false;
  }

  void reembed_patch(int side, int patch, CoarseToFineLevel& level) {
    ++level.patch_repairs;
    if (tutte_patch(side, patch, Weights::mean_value, level)) return;
    ++level.uniform_repairs;
    if (tutte_patch(side, patch, Weights::uniform, level)) return;
    throw PreconditionError("ISM: patch " + std::to_string(patch) + " of mesh " + (side == 0 ? "A" : "B") +
                            " cannot be embedded in its chart at " +
                            std::to_string(drawing_[side]->level().live_vertices()) + " vertices");
  }

  // Energy of one patch (all cells between the two meshes' faces in it).
  double patch_energy(int patch) {
    std::vector<std::uint32_t> faces;
    for (const auto& [f, corners] : drawing_[0]->level().live_face_list())
      if (drawing_[0]->patch_of_face(f) == patch) faces.push_back(f);
    return cell_energy(0, faces, options_.metric);
  }

  // A global step of each level: each mesh's patch re-embedded by mean-value weights,
  // kept only where it lowers the energy (the coarse-to-fine local moves then refine).
  void try_reembedding(CoarseToFineLevel& level) {
    for_each_patch(level, [&](int patch, CoarseToFineLevel& part) {
      std::array<std::vector<std::uint32_t>, 2> inner;
      std::array<std::vector<Point_2>, 2> before;
      for (int side = 0; side < 2; ++side) {
        Drawing& d = *drawing_[side];
        for (std::uint32_t v = 0; v < d.charts().size(); ++v)
          if (d.level().vertex_alive(v) && d.is_patch_vertex(v) && d.patch_of_vertex(v) == patch) {
            inner[side].push_back(v);
            before[side].push_back(d.charts()[v]);
          }
      }
      if (inner[0].empty() && inner[1].empty()) return;
      const double old_energy = patch_energy(patch);
      const bool ok = tutte_patch(0, patch, Weights::mean_value, part) && tutte_patch(1, patch, Weights::mean_value, part);
      const double new_energy = ok ? patch_energy(patch) : -1;
      if (ok && new_energy < old_energy) {
        ++part.reembeddings;
        return;
      }
      for (int side = 0; side < 2; ++side)
        for (std::size_t i = 0; i < inner[side].size(); ++i) drawing_[side]->move(inner[side][i], before[side][i]);
    });
  }

  // What scales a cell's term: the meshes' areas and the metric.
  struct TermScale {
    double ta, tb, scale;
    IsmMetric metric;
  };
  TermScale term_scale(IsmMetric metric) const {
    const double ta = drawing_[0]->total_area(), tb = drawing_[1]->total_area();
    return {ta, tb, ta / tb, metric};
  }
  // The energy of a cell of chart area `area` between a piece of `side` (metric gp) and
  // one of the other side (gq).
  static double cell_value(int side, double area, const Metric& gp, const Metric& gq, const TermScale& t) {
    return area * (side == 0 ? cell_term(gp, gq, t.ta, t.tb, t.scale, t.metric) : cell_term(gq, gp, t.ta, t.tb, t.scale, t.metric));
  }

  // Each face g of the other side that face f of `side` may meet, once, with its
  // drawing: visit(g, drawn). With `skip` (sorted), those faces are left out.
  template <class Visit>
  void faces_met(int side, std::uint32_t f, const DrawnFace& ours, const std::vector<std::uint32_t>* skip, Visit&& visit) {
    const Drawing& d = *drawing_[side];
    const Drawing& o = *drawing_[1 - side];
    const FaceGrid& grid = o.grid(d.patch_of_face(f));
    // A face of the other side may meet several of ours: each pair once. The stamps
    // count per patch, so that patches can be evaluated on separate threads.
    std::uint32_t& query = query_[static_cast<std::size_t>(d.patch_of_face(f))];
    ++query;
    grid.query(grid.range(ours.bounds), [&](std::uint32_t g) {
      if (stamp_[1 - side][g] == query) return;
      stamp_[1 - side][g] = query;
      if (skip && std::binary_search(skip->begin(), skip->end(), g)) return;
      const DrawnFace& theirs = o.drawn(g);
      if (disjoint(ours.box, theirs.box)) return;
      visit(g, theirs);
    });
  }

  // The cells between piece i of `ours` (a face of `side`, the piece with a metric)
  // and the pieces of `theirs`, in the order the energies add them: cell(j, area, value).
  template <class Cell>
  static void piece_cells(int side, const DrawnFace& ours, std::size_t i, const DrawnFace& theirs, const TermScale& t,
                          Cell&& cell) {
    for (std::size_t j = 0; j < theirs.pieces.size(); ++j) {
      if (disjoint(ours.boxes[i], theirs.boxes[j])) continue;
      const double area = overlap_area(ours.pieces[i].chart, theirs.pieces[j].chart);
      if (!(area > 0)) continue;
      const std::optional<Metric>& gq = theirs.metrics[j];
      if (!gq) continue;
      cell(j, area, cell_value(side, area, *ours.metrics[i], *gq, t));
    }
  }

  // The energy of the cells between `faces` of `side` and the other side's faces, both
  // as drawn (pieces), so that the parts of boundary faces beyond their chords count.
  double cell_energy(int side, const std::vector<std::uint32_t>& faces, IsmMetric metric) {
    const Drawing& d = *drawing_[side];
    const TermScale t = term_scale(metric);
    double energy = 0;
    for (const std::uint32_t f : faces) {
      const DrawnFace& ours = d.drawn(f);
      // A face flat in space (three collinear corners, which coarse levels of meshes
      // with straight beams can have) carries no stretch the optimizer could change:
      // its pieces have no metric and count nothing, so its neighbours still move.
      if (!ours.chart_positive) return infinite;
      faces_met(side, f, ours, nullptr, [&](std::uint32_t, const DrawnFace& theirs) {
        for (std::size_t i = 0; i < ours.pieces.size(); ++i) {
          if (!ours.metrics[i] || disjoint(ours.boxes[i], theirs.box)) continue;
          piece_cells(side, ours, i, theirs, t, [&](std::size_t, double, double value) { energy += value; });
        }
      });
    }
    return energy;
  }

  // cell_energy(side, {f}, metric), without the cells with the other side's faces in
  // `skip` (sorted; may be null), added to `energy`: the same doubles added in the same
  // order, reusing what `cache` kept of f's last evaluation. A piece drawn in
  // the same chart triangle as then (matched from either end of the piece list, where a
  // slide leaves pieces alone: it moves one point of a fan) meets the same cells, whose
  // areas are reused, and their values too when the piece's 3D triangle is also the
  // same; only the faces met whose drawing changed and the new pieces are clipped
  // again. This is what makes a slide cheap where one mesh is much coarser (pyramid
  // frame / Eiffel): a coarse face's fan spans hundreds of the fine mesh's faces, and a
  // slide moves one point of it. False when f's chart triangle is not positive (an
  // infinite energy, as cell_energy).
  bool add_face_energy(int side, std::uint32_t f, IsmMetric metric, const std::vector<std::uint32_t>* skip,
                       FaceTermCache& cache, double& energy) {
    const DrawnFace& ours = drawing_[side]->drawn(f);
    if (!ours.chart_positive) return false;
    const TermScale t = term_scale(metric);
    const std::size_t n = ours.pieces.size(), m = cache.pieces.size();
    const auto same_chart = [&](std::size_t i, std::size_t k) { return ours.pieces[i].chart == cache.pieces[k].chart; };
    std::size_t prefix = 0, suffix = 0;
    while (prefix < std::min(n, m) && same_chart(prefix, prefix)) ++prefix;
    while (suffix < std::min(n, m) - prefix && same_chart(n - 1 - suffix, m - 1 - suffix)) ++suffix;
    // By piece: the cached piece with its chart triangle (none: -1), and whether its 3D
    // triangle is the same too. A piece whose metric appeared or vanished is new.
    std::vector<std::ptrdiff_t> old(n, -1);
    std::vector<char> same(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      const std::ptrdiff_t k = i < prefix ? std::ptrdiff_t(i) : i >= n - suffix ? std::ptrdiff_t(i + m - n) : -1;
      if (k < 0 || ours.metrics[i].has_value() != (cache.had_metric[std::size_t(k)] != 0)) continue;
      old[i] = k;
      same[i] = ours.pieces[i].space == cache.pieces[std::size_t(k)].space;
    }
    std::vector<FaceTermCache::Cell> cells;
    double sum = energy;  // a local: the compiler keeps it in a register
    faces_met(side, f, ours, skip, [&](std::uint32_t g, const DrawnFace& theirs) {
      FaceTermCache::Met& met = cache.met[g];
      const bool known = met.revision == theirs.revision;
      cells.clear();
      cells.reserve(met.cells.size() + 8);
      std::size_t at = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const std::optional<Metric>& gp = ours.metrics[i];
        if (!gp || disjoint(ours.boxes[i], theirs.box)) continue;
        if (!known || old[i] < 0) {
          piece_cells(side, ours, i, theirs, t, [&](std::size_t j, double area, double value) {
            sum += value;
            cells.push_back({std::uint32_t(i), std::uint32_t(j), area, value});
          });
          continue;
        }
        const std::uint32_t k = std::uint32_t(old[i]);
        while (at < met.cells.size() && met.cells[at].piece < k) ++at;
        for (; at < met.cells.size() && met.cells[at].piece == k; ++at) {
          FaceTermCache::Cell& c = cells.emplace_back(met.cells[at]);
          c.piece = std::uint32_t(i);
          if (!same[i]) c.value = cell_value(side, c.area, *gp, *theirs.metrics[c.theirs], t);
          sum += c.value;
        }
      }
      met.revision = theirs.revision;
      met.cells.swap(cells);
    });
    energy = sum;
    cache.pieces = ours.pieces;
    cache.had_metric.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) cache.had_metric[i] = ours.metrics[i].has_value();
    return true;
  }

  // Per unit chart area of a cell: the symmetric stretch density (each direction
  // weighted by its image's area, both surfaces at unit area) or the conformal one.
  static double cell_term(const Metric& g0, const Metric& g1, double ta, double tb, double scale, IsmMetric metric) {
    const double j0 = std::sqrt(g0.det()), j1 = std::sqrt(g1.det());
    if (metric == IsmMetric::conformal) return j0 / ta * trace_of_quotient(g0, g1) / (2 * j1 / j0);
    return j1 / tb * scale * trace_of_quotient(g0, g1) / 2 + j0 / ta * trace_of_quotient(g1, g0) / scale / 2;
  }

  // Symmetric stretch of the current levels: sqrt((E_ab + E_ba) / 2).
  // Summed by patch (in parallel), then over patches in order.
  double stretch() {
    const Drawing& d = *drawing_[0];
    std::vector<std::vector<std::uint32_t>> by_patch(frames_.size());
    for (const auto& [f, corners] : d.level().live_face_list())
      by_patch[static_cast<std::size_t>(d.patch_of_face(f))].push_back(f);
    std::vector<double> energy(frames_.size(), 0.0);
    CoarseToFineLevel unused;
    for_each_patch(unused, [&](int patch, CoarseToFineLevel&) {
      for (const std::uint32_t f : by_patch[static_cast<std::size_t>(patch)])
        energy[static_cast<std::size_t>(patch)] += cell_energy(0, {f}, IsmMetric::stretch);
    });
    double total = 0;
    for (const double e : energy) total += e;
    return std::sqrt(total / 2);
  }

  double local_energy(int side, std::uint32_t u) {
    const std::vector<std::uint32_t>& faces = drawing_[side]->level().incident_faces(u);
    return cell_energy(side, faces, options_.metric);
  }

  // Line searches inside the kernel of u's one-ring (slide 19).
  // `directions` fixed lines after the steepest-descent line (options_.line_directions
  // when negative).
  void optimize_vertex(int side, std::uint32_t u, CoarseToFineLevel& level, int directions_wanted = -1) {
    Drawing& d = *drawing_[side];
    const std::vector<Point_2> ring = ring_polygon(side, u);
    if (ring.size() < 3) return;
    const Point_2 start = d.charts()[u];
    double best_energy = local_energy(side, u);
    if (!std::isfinite(best_energy)) return;
    Point_2 best = start;
    // Directions: steepest descent, then fixed ones k pi / n. The gradient is a central
    // difference with a step of 1e-4 of the ring's size: it only proposes a line, whose
    // points are then evaluated and, if kept, certified exactly.
    double size = 0;
    for (const Point_2& p : ring) size = std::max(size, std::abs(p.x() - start.x()) + std::abs(p.y() - start.y()));
    std::vector<std::pair<double, double>> lines;
    {
      const double h = 1e-4 * size;
      auto at = [&](double x, double y) {
        d.move(u, Point_2(x, y));
        return local_energy(side, u);
      };
      const double gx = at(start.x() + h, start.y()) - at(start.x() - h, start.y());
      const double gy = at(start.x(), start.y() + h) - at(start.x(), start.y() - h);
      d.move(u, start);
      const double norm = std::hypot(gx, gy);
      if (std::isfinite(norm) && norm > 0) lines.emplace_back(-gx / norm, -gy / norm);
    }
    const int directions = std::max(0, directions_wanted >= 0 ? directions_wanted : options_.line_directions);
    for (int k = 0; k < directions; ++k) lines.emplace_back(std::cos(pi * k / directions), std::sin(pi * k / directions));
    for (const auto& [dx, dy] : lines) {
      // The chord of the kernel through `best` along (dx, dy): every ring edge a -> b
      // keeps the point on its left.
      double lo = -infinite, hi = infinite;
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const Point_2 &a = ring[i], &b = ring[(i + 1) % ring.size()];
        const double ex = b.x() - a.x(), ey = b.y() - a.y();
        const double c0 = ex * (best.y() - a.y()) - ey * (best.x() - a.x());
        const double c1 = ex * dy - ey * dx;
        if (c1 > 0) lo = std::max(lo, -c0 / c1);
        else if (c1 < 0) hi = std::min(hi, -c0 / c1);
        else if (c0 <= 0) lo = hi = 0;
      }
      if (!(lo < 0 && hi > 0)) continue;
      lo *= 0.95;
      hi *= 0.95;
      const Point_2 origin = best;
      auto energy_at = [&](double t) {
        d.move(u, Point_2(origin.x() + t * dx, origin.y() + t * dy));
        return local_energy(side, u);
      };
      const auto [t, f] = golden_section(lo, hi, options_.line_evaluations, energy_at);
      if (f < best_energy) {
        best_energy = f;
        best = Point_2(origin.x() + t * dx, origin.y() + t * dy);
      }
      d.move(u, origin);
    }
    if (best == start) return;
    d.move(u, best);
    const std::vector<Triangle_2> star = star_triangles(side, u);
    // Kept only when exact: through the validation layer when every step is certified.
    const bool ok = options_.validate == IsmValidation::every_step && options_.certify_region ? certify(star, level)
                                                                                           : positive_exactly(star);
    if (ok) {
      ++level.moves_accepted;
    } else {
      d.move(u, start);  // undone, counted
      ++level.moves_rejected;
    }
  }

  // Slides path vertex u along its path (one golden-section search strictly between
  // its alive neighbours' fractions) to lower the energy of every cell whose drawing
  // the slide changes: those of u's faces on both sides of the path, and those of the
  // other mesh's faces that hold u's point on their path side. The seed lets vertices
  // cross paths; this is the part of that freedom that keeps the partition: the
  // correspondence along a path is optimized instead of fixed by arc length. A kept
  // slide is certified like a move (u's faces strictly counterclockwise in both charts).
  void optimize_path_vertex(int side, std::uint32_t u, CoarseToFineLevel& level) {
    if (!options_.slide_path_vertices) return;
    Drawing& d = *drawing_[side];
    Drawing& o = *drawing_[1 - side];
    const std::uint32_t path = static_cast<std::uint32_t>(d.vertex_path(u));
    const auto [lo, hi] = d.slide_range(u);
    const double start = d.fraction(u);
    // The other mesh's faces u's point can land on while it stays inside (lo, hi).
    const std::vector<std::uint32_t> theirs = o.faces_along_path(path, lo, hi);
    if (theirs.empty()) return;  // the other mesh has no vertex on this path yet
    // u's faces do not change while it slides: sorted once, to leave them out of the
    // other mesh's side of the sum.
    std::vector<std::uint32_t> ours = d.level().incident_faces(u);
    std::sort(ours.begin(), ours.end());
    // Their side of the sum face by face: a face of theirs meets only faces of ours that
    // stay put (u's own are left out), so its term changes only when its own drawing
    // does, which u's point changes only where it enters or leaves the face's side. A
    // term is reused while the face is drawn in the same pieces (compared exactly): the
    // reused value is the energy of the same cells, equal to a recomputation up to the
    // order of its sum (the grid's lists reorder as u's faces move), so maps can differ
    // from the uncached search in the last bits of a comparison; on spot / 381 and
    // komainu they did not (compared byte for byte). The search stays linear in the
    // evaluations instead of evaluations times the faces along the range.
    std::vector<std::vector<Piece>> drawn_as(theirs.size());
    std::vector<double> term(theirs.size(), 0.0);
    // A term that must be recomputed, and u's own faces' energy, reuse the cells of the
    // pieces the slide left alone (add_face_energy: the same sums, hence the same maps).
    std::vector<FaceTermCache> our_cells(ours.size()), their_cells(theirs.size());
    auto energy_at = [&](double fraction) {
      if (fraction != d.fraction(u)) slide(side, u, fraction, theirs);
      if (!options_.reuse_slide_cells) {
        for (FaceTermCache& c : our_cells) c = {};
        for (FaceTermCache& c : their_cells) c = {};
      }
      double energy = 0;
      for (std::size_t k = 0; k < ours.size(); ++k)
        if (!add_face_energy(side, ours[k], options_.metric, nullptr, our_cells[k], energy)) return infinite;
      for (std::size_t i = 0; i < theirs.size(); ++i) {
        const std::vector<Piece>& pieces = o.drawn(theirs[i]).pieces;
        if (!same_pieces(pieces, drawn_as[i]) || drawn_as[i].empty()) {
          term[i] = 0;
          if (!add_face_energy(1 - side, theirs[i], options_.metric, &ours, their_cells[i], term[i])) term[i] = infinite;
          drawn_as[i] = pieces;
        }
        energy += term[i];
      }
      return energy;
    };
    const double start_energy = energy_at(start);
    if (!std::isfinite(start_energy)) return;
    // On the interval shrunk towards u as for a move.
    auto [best, best_energy] =
        golden_section(start - 0.95 * (start - lo), start + 0.95 * (hi - start), options_.line_evaluations, energy_at);
    // The energy is often least where u meets a vertex of the other mesh on the path, and
    // a search that stops a few ulps away leaves cells too thin for the map's rounded
    // places (two nodes rounding to one place fail the certificate): the other mesh's
    // vertices in the range are candidates of their own, and a point that close snaps.
    // The tolerance only chooses a candidate of the optimizer (it decides nothing about
    // the map): the kept position is certified exactly like any other.
    // Where the other mesh is much finer along the path (pyramid frame / Eiffel: hundreds
    // of its vertices in one range), only the nearest candidates on either side of the
    // golden-section minimum are tried: each costs an evaluation of u's faces, which such
    // a pair draws across hundreds of the other mesh's faces, and the slide pass of one
    // level took half an hour. Ranges with few candidates (every pair of similar
    // resolutions) try them all, as before.
    std::vector<double> candidates = o.fractions_on_path(path, lo, hi);
    if (candidates.size() > 2 * nearest_slide_candidates) {
      const std::size_t at = static_cast<std::size_t>(std::lower_bound(candidates.begin(), candidates.end(), best) -
                                                      candidates.begin());
      const std::size_t first = at - std::min(at, nearest_slide_candidates);
      const std::size_t last = std::min(candidates.size(), at + nearest_slide_candidates);
      candidates = std::vector<double>(candidates.begin() + static_cast<std::ptrdiff_t>(first),
                                       candidates.begin() + static_cast<std::ptrdiff_t>(last));
    }
    for (const double q : candidates) {
      if (std::abs(best - q) <= 1e-9 * (hi - lo)) best = q, best_energy = energy_at(q);
      const double e = q == best ? best_energy : energy_at(q);
      if (e < best_energy) best = q, best_energy = e;
    }
    // Kept only strictly inside the range, as rounded in both directions a side is drawn.
    const bool ordered = strictly_between(best, lo, hi);
    // A gain within rounding noise is none: on a map that is already an isometry along
    // the path (a mesh onto itself), the exact minimum stays where it is.
    if (!(best_energy < start_energy - 1e-12 * std::abs(start_energy)) || !ordered) {
      energy_at(start);
      return;
    }
    energy_at(best);
    const std::vector<Triangle_2> star = star_triangles(side, u);
    const bool ok = options_.validate == IsmValidation::every_step && options_.certify_region ? certify(star, level)
                                                                                           : positive_exactly(star);
    if (ok) {
      ++level.moves_accepted;
      ++level.path_moves_accepted;
    } else {
      energy_at(start);  // undone, counted
      ++level.moves_rejected;
    }
  }

  // A split path vertex whose faces are not all valid where it was placed: tried at
  // fractions k / 8 of its range, from the middle outwards, kept at the first where its
  // faces in both charts are (through the validation layer when every step is).
  bool slide_into_place(int side, std::uint32_t u, CoarseToFineLevel& level) {
    Drawing& d = *drawing_[side];
    Drawing& o = *drawing_[1 - side];
    const std::uint32_t path = static_cast<std::uint32_t>(d.vertex_path(u));
    const auto [lo, hi] = d.slide_range(u);
    const std::vector<std::uint32_t> theirs = o.faces_along_path(path, lo, hi);
    const double start = d.fraction(u);
    for (const int k : {4, 3, 5, 2, 6, 1, 7}) {
      const double f = lo + (hi - lo) * k / 8.0;
      if (!strictly_between(f, lo, hi) || f == start) continue;
      slide(side, u, f, theirs);
      if (positive_exactly(star_triangles(side, u)) && valid_star(side, u, level)) return true;
    }
    slide(side, u, start, theirs);
    return false;
  }

  // Slides path vertex u of `side` to `fraction`; `theirs` are the other mesh's faces
  // its point can leave or land on (faces_along_path of its range), drawn anew.
  void slide(int side, std::uint32_t u, double fraction, const std::vector<std::uint32_t>& theirs) {
    drawing_[side]->slide(u, fraction);
    drawing_[1 - side]->redraw(theirs);
  }

  // Every alive path vertex of A, then of B, path by path in the classes of
  // colour_paths (a slide changes the drawings of two patches on both meshes), each
  // path's in increasing id; once per level.
  void slide_pass(CoarseToFineLevel& level) {
    for (int side = 0; side < 2; ++side) {
      const Drawing& d = *drawing_[side];
      std::vector<std::vector<std::uint32_t>> by_path(path_patches_.size());
      for (std::uint32_t v = 0; v < d.charts().size(); ++v)
        if (d.level().vertex_alive(v) && d.vertex_path(v) >= 0) by_path[static_cast<std::size_t>(d.vertex_path(v))].push_back(v);
      std::size_t classes_done = 0;
      for (const std::vector<std::uint32_t>& paths : path_classes_) {
        std::vector<std::size_t> cost;
        for (const std::uint32_t path : paths) cost.push_back(by_path[path].size());
        const auto slide = [&](std::size_t i, CoarseToFineLevel& part) {
          for (const std::uint32_t v : by_path[paths[i]]) optimize_path_vertex(side, v, part);
        };
        run_jobs(paths.size(), level, slide, cost);
        ++classes_done;
        report_if_quiet([&] {
          return level_name() + ": sliding mesh " + (side == 0 ? "A" : "B") +
                 "'s path vertices, " + std::to_string(classes_done) + " of " + std::to_string(path_classes_.size()) +
                 " classes of paths";
        });
      }
    }
  }

  // On A, then on B: every alive path vertex in increasing id tried lifted off its path
  // (try_lift), then every path edge tried pushed (try_push); once per coarse level,
  // after the slides.
  void cross_pass(CoarseToFineLevel& level) {
    for (int side = 0; side < 2; ++side) {
      const Drawing& d = *drawing_[side];
      std::vector<std::uint32_t> on_paths;
      for (std::uint32_t v = 0; v < d.charts().size(); ++v)
        if (d.level().vertex_alive(v) && d.vertex_path(v) >= 0) on_paths.push_back(v);
      for (const std::uint32_t v : on_paths)
        if (d.vertex_path(v) >= 0) try_lift(side, v, level);
      // Then every path edge pushed over the faces beside it, path by path; after a
      // push at entry i the next edge tried is its second half (w, b).
      for (std::size_t path = 0; path < d.partition().paths.size(); ++path)
        for (std::size_t i = 0; i + 1 < d.partition().paths[path].size(); ++i)
          for (const bool left : {true, false})
            if (try_push(side, path, i, left, level)) break;
    }
  }

  // Path `path`'s edge from chain entry i (a, b) of `side` moves over the face (a, b, w)
  // on its `left` (or right), w a vertex of that face's patch (Drawing::push): w joins
  // the path at the fraction dividing (a, b)'s range as its 3D distances to a and b do,
  // then slides along it (optimize_path_vertex). Kept as a lift is (try_lift); true
  // when kept.
  bool try_push(int side, std::size_t path, std::size_t i, bool left, CoarseToFineLevel& level) {
    Drawing& d = *drawing_[side];
    Drawing& o = *drawing_[1 - side];
    const std::optional<PushSite> site = d.push_site_of(path, i, left);
    if (!site) return false;
    const std::uint32_t w = site->vertex;
    const double lo = d.fraction_at(path, i), hi = d.fraction_at(path, i + 1);
    const std::vector<std::uint32_t> theirs = o.faces_along_path(static_cast<std::uint32_t>(path), lo, hi);
    if (theirs.empty()) return false;  // the other mesh has no vertex on this path yet
    const std::uint32_t a = d.partition().paths[path][i], b = d.partition().paths[path][i + 1];
    const double to_a = std::sqrt(CGAL::squared_distance(d.point(w), d.point(a)));
    const double to_b = std::sqrt(CGAL::squared_distance(d.point(w), d.point(b)));
    double fraction = lo + (hi - lo) * to_a / (to_a + to_b);
    if (!strictly_between(fraction, lo, hi)) fraction = lo + 0.5 * (hi - lo);
    if (!strictly_between(fraction, lo, hi)) return false;
    const std::vector<std::uint32_t> ours = d.crossing_faces(w, a, b);
    const double before = cells_energy(side, ours, theirs);
    if (!std::isfinite(before)) return false;
    const std::optional<Drawing::Push> push = d.push(path, i, left, fraction);
    if (!push) return false;
    o.redraw(theirs);
    const auto undo = [&] {
      d.undo_push(*push);  // the grids too, as they were before it
      o.redraw(theirs);
      ++level.crossings_rejected;
      return false;
    };
    if (!positive_exactly(star_triangles(side, w))) return undo();
    // Nearly every push is refused for its energy, most of them far above: the face
    // pushed over is drawn between three points of the other chart's side. One whose
    // energy at its first fraction is more than four times what it was is refused
    // without the slide (on 384 / 398, 95 % of the refusals; the pushes kept had been at
    // 0.7 to 3.4 times). An optimizer's shortcut: what is kept is decided as below.
    if (!(cells_energy(side, ours, theirs) <= 4 * before)) return undo();
    CoarseToFineLevel trial;
    optimize_path_vertex(side, w, trial);
    if (!keep_crossing(side, w, before, ours, theirs, trial, level)) return undo();
    return true;
  }

  // Whether a crossing of `side` that moved vertex v stays: the energy of the cells it
  // changed (`before` it) fell, v's faces certify, and the remaining splits can follow.
  // A kept one counts, with the moves made for it (`trial`).
  bool keep_crossing(int side, std::uint32_t v, double before, const std::vector<std::uint32_t>& ours,
                     const std::vector<std::uint32_t>& theirs, const CoarseToFineLevel& trial, CoarseToFineLevel& level) {
    const double after = cells_energy(side, ours, theirs);
    if (!(after < before - 1e-12 * std::abs(before)) || !valid_star(side, v, level) || !splits_can_follow(side))
      return false;
    ++level.crossings_accepted;
    level.moves_accepted += trial.moves_accepted;
    level.moves_rejected += trial.moves_rejected;
    level.steps_certified += trial.steps_certified;
    level.certification_failures += trial.certification_failures;
    return true;
  }

  // The energy of the cells of `ours` (faces of `side`) and of `theirs` (faces of the
  // other mesh, without their cells with `ours`): each cell once. Infinite when a face
  // of either is not positive in its chart.
  double cells_energy(int side, const std::vector<std::uint32_t>& ours, const std::vector<std::uint32_t>& theirs) {
    double energy = 0;
    for (const std::uint32_t f : ours) {
      FaceTermCache fresh;
      if (!add_face_energy(side, f, options_.metric, nullptr, fresh, energy)) return infinite;
    }
    for (const std::uint32_t g : theirs) {
      FaceTermCache fresh;
      if (!add_face_energy(1 - side, g, options_.metric, &ours, fresh, energy)) return infinite;
    }
    return energy;
  }

  // Path vertex v of `side` crosses the path it is on, into the patch of its other
  // faces, when it has one face on one side (Drawing::lift; the other mesh's patches are
  // unchanged, so v's image leaves the patch it was on the side of): placed at the
  // kernel point of its new one-ring and optimized there. Kept when the energy of every
  // cell whose drawing changed (v's faces, the face beyond its path neighbours' edge, the
  // other mesh's faces that held v's point) is lower, v's faces certify in its new
  // chart, and the remaining splits can carry the moved path (splits_can_follow);
  // otherwise undone exactly, counted.
  void try_lift(int side, std::uint32_t v, CoarseToFineLevel& level) {
    Drawing& d = *drawing_[side];
    Drawing& o = *drawing_[1 - side];
    if (!d.lift_site_of(v)) return;
    const std::uint32_t path = static_cast<std::uint32_t>(d.vertex_path(v));
    const double fraction = d.fraction(v);
    const std::vector<std::uint32_t> theirs = o.faces_along_path(path, fraction, fraction);
    if (theirs.empty()) return;  // the other mesh has no vertex on this path yet
    const std::vector<std::uint32_t> ours = d.lift_faces(v);
    const double before = cells_energy(side, ours, theirs);
    if (!std::isfinite(before)) return;
    const std::optional<Drawing::Lift> lift = d.lift(v);
    if (!lift) return;
    o.other_changed_path_point(path, fraction);
    const auto undo = [&] {
      d.undo_lift(*lift);
      o.other_changed_path_point(path, fraction);
      ++level.crossings_rejected;
    };
    const std::optional<Point_2> x = kernel_point(side, v);
    if (!x) return undo();
    d.move(v, *x);
    if (!positive_exactly(star_triangles(side, v))) return undo();
    CoarseToFineLevel trial;
    optimize_vertex(side, v, trial);
    if (!keep_crossing(side, v, before, ours, theirs, trial, level)) undo();
  }

  // Whether the splits of `side` not yet undone carry its current paths to full
  // resolution (carry_keeping_roles refuses none): replayed on copies, from
  // connectivity alone.
  bool splits_can_follow(int side) const {
    const Drawing& d = *drawing_[side];
    MeshLevel level = d.level();
    LevelPartition partition = d.partition();
    const std::vector<VertexSplit>& collapses = simplified_[side].pm.collapses;
    for (std::size_t k = next_[side]; k-- > 0;) {
      level.split(collapses[k]);
      if (!carry_keeping_roles(level, collapses[k], d.original(), partition)) return false;
    }
    return true;
  }

  // Paths in classes whose members bound no common patch, in increasing path id, each
  // class in increasing id (greedy colouring): a slide reads and writes only the two
  // patches of its path on both meshes, so the paths of one class slide at once and
  // the map does not depend on the thread count.
  void colour_paths() {
    std::size_t paths = 0;
    for (const PatchFrame& frame : frames_)
      for (const std::uint32_t path : frame.path) paths = std::max<std::size_t>(paths, path + 1);
    path_patches_.assign(paths, {});
    for (std::size_t p = 0; p < frames_.size(); ++p)
      for (const std::uint32_t path : frames_[p].path) path_patches_[path].push_back(static_cast<int>(p));
    std::vector<int> colour_of(paths, -1);
    std::vector<std::vector<char>> patch_has_colour(frames_.size());
    for (std::size_t path = 0; path < paths; ++path) {
      int colour = 0;
      for (;; ++colour) {
        bool free = true;
        for (const int p : path_patches_[path])
          free = free && !(static_cast<std::size_t>(colour) < patch_has_colour[static_cast<std::size_t>(p)].size() &&
                           patch_has_colour[static_cast<std::size_t>(p)][static_cast<std::size_t>(colour)]);
        if (free) break;
      }
      colour_of[path] = colour;
      for (const int p : path_patches_[path]) {
        std::vector<char>& has = patch_has_colour[static_cast<std::size_t>(p)];
        if (has.size() <= static_cast<std::size_t>(colour)) has.resize(static_cast<std::size_t>(colour) + 1, 0);
        has[static_cast<std::size_t>(colour)] = 1;
      }
      if (path_classes_.size() <= static_cast<std::size_t>(colour)) path_classes_.resize(static_cast<std::size_t>(colour) + 1);
      path_classes_[static_cast<std::size_t>(colour)].push_back(static_cast<std::uint32_t>(path));
    }
  }

  void sweep_patch(int patch, CoarseToFineLevel& level) {
    for (int side = 0; side < 2; ++side) {
      Drawing& d = *drawing_[side];
      for (std::uint32_t v = 0; v < d.charts().size(); ++v)
        if (d.level().vertex_alive(v) && d.is_patch_vertex(v) && d.patch_of_vertex(v) == patch)
          optimize_vertex(side, v, level);
    }
  }

  // A global pass: every patch vertex of A, then of B, in increasing id within its
  // patch. A vertex's energy involves only its patch's chart, so patches run on
  // separate threads and the result is the same as one thread's.
  void sweep(CoarseToFineLevel& level) {
    for (int side = 0; side < 2; ++side) {
      const Drawing& d = *drawing_[side];
      std::vector<std::vector<std::uint32_t>> by_patch(frames_.size());
      for (std::uint32_t v = 0; v < d.charts().size(); ++v)
        if (d.level().vertex_alive(v) && d.is_patch_vertex(v))
          by_patch[static_cast<std::size_t>(d.patch_of_vertex(v))].push_back(v);
      for_each_patch(level, [&](int patch, CoarseToFineLevel& part) {
        for (const std::uint32_t v : by_patch[static_cast<std::size_t>(patch)]) optimize_vertex(side, v, part);
      });
    }
  }

  // Runs work(patch, counts) for every patch on up to options_.threads threads, each
  // patch's counts added to `level` in patch order. \pre work touches only that
  // patch's vertices, faces and counters.
  template <class Work>
  void for_each_patch(CoarseToFineLevel& level, Work&& work) {
    std::vector<std::size_t> faces(frames_.size(), 0);
    for (int side = 0; side < 2; ++side)
      for (const auto& [f, corners] : drawing_[side]->level().live_face_list())
        ++faces[static_cast<std::size_t>(drawing_[side]->patch_of_face(f))];
    run_jobs(frames_.size(), level, [&](std::size_t p, CoarseToFineLevel& part) { work(static_cast<int>(p), part); },
             faces);
  }

  // Runs work(job, counts) for jobs 0 .. n - 1 on up to options_.threads threads, each
  // job's counts added to `level` in job order (kernel/run_jobs.h); the exception of the
  // first failing job to start is rethrown. Jobs start in decreasing `cost` (ties in
  // increasing index; empty: in index order), so that a large patch does not start last
  // and leave the other threads idle; which thread runs a job never changes what it
  // computes. \pre jobs touch disjoint data.
  template <class Work>
  void run_jobs(std::size_t jobs, CoarseToFineLevel& level, Work&& work, const std::vector<std::size_t>& cost = {}) {
    if (jobs == 0) return;
    std::vector<std::size_t> order(jobs);
    for (std::size_t j = 0; j < jobs; ++j) order[j] = j;
    if (cost.size() == jobs)
      std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return cost[i] > cost[j]; });
    std::vector<CoarseToFineLevel> parts(jobs);
    ism::run_jobs(jobs, options_.threads, [&](std::size_t k) { work(order[k], parts[order[k]]); });
    for (std::size_t p = 0; p < jobs; ++p) {
      level.moves_accepted += parts[p].moves_accepted;
      level.path_moves_accepted += parts[p].path_moves_accepted;
      level.moves_rejected += parts[p].moves_rejected;
      level.steps_certified += parts[p].steps_certified;
      level.certification_failures += parts[p].certification_failures;
      level.repairs += parts[p].repairs;
      level.reembeddings += parts[p].reembeddings;
      level.patch_repairs += parts[p].patch_repairs;
      level.uniform_repairs += parts[p].uniform_repairs;
    }
  }

  // A global pass (slide 15's "occasional global passes"), the level's statistics,
  // and with validate == levels the whole drawing certified exactly.
  void finish_level(CoarseToFineLevel& level, int sweeps, bool full_resolution) {
    level.vertices_a = drawing_[0]->level().live_vertices();
    level.vertices_b = drawing_[1]->level().live_vertices();
    if (!optimize_) return;  // the unoptimized run measures only its final level
    level.seconds_splits = level_clock_.seconds();
    level.stretch_before_sweep = stretch();
    Stopwatch phase;
    try_reembedding(level);
    level.seconds_reembedding = phase.seconds();
    phase.restart();
    for (int k = 0; k < sweeps; ++k) {
      report_if_quiet([&] { return level_name() + ": global pass " + std::to_string(k + 1) + " of " + std::to_string(sweeps); });
      sweep(level);
    }
    level.seconds_sweeps = phase.seconds();
    phase.restart();
    report_if_quiet([&] { return level_name() + ": sliding the path vertices"; });
    slide_pass(level);
    // Not at full resolution: a crossing there moves a path by one face of the input,
    // and its candidates cost most there (on hand plain / vulcan, half the time of all
    // levels' crossings for one kept move).
    if (options_.cross_paths && !full_resolution) {
      report_if_quiet([&] { return level_name() + ": moving paths across faces"; });
      cross_pass(level);
    }
    level.seconds_slides = phase.seconds();
    level.stretch_after_sweep = stretch();
    if (options_.validate == IsmValidation::levels) {
      for (int side = 0; side < 2; ++side) {
        std::vector<Triangle_2> all;
        for (const auto& [f, corners] : drawing_[side]->level().live_face_list()) all.push_back(drawing_[side]->chart_triangle(f));
        if (!certify(all, level))
          throw PreconditionError("ISM: the drawing of mesh " + std::string(side == 0 ? "A" : "B") +
                                  " does not certify at " + std::to_string(level.vertices_a + level.vertices_b) +
                                  " vertices");
      }
    }
    report(level_name() + ": " + std::to_string(level.vertices_a) + " + " +
           std::to_string(level.vertices_b) + " vertices, stretch " + std::to_string(level.stretch_before_sweep) +
           " -> " + std::to_string(level.stretch_after_sweep) + ", " + std::to_string(level.moves_accepted) +
           " moves (" + std::to_string(level.moves_rejected) + " undone), " + std::to_string(level.repairs) +
           " repairs (" + std::to_string(level.patch_repairs) + " by re-embedding a patch, " +
           std::to_string(level.uniform_repairs) + " with uniform weights), " + std::to_string(level.reembeddings) +
           " patch re-embeddings kept");
    result_.levels.push_back(level);
    level = CoarseToFineLevel{};
    level_clock_.restart();
  }

  const MeshPartition& partition_;
  const std::array<ConstrainedSimplification, 2>& simplified_;
  CoarseToFineOptions options_;
  bool optimize_;
  std::vector<PatchFrame> frames_;
  std::array<std::optional<Drawing>, 2> drawing_;
  std::vector<std::vector<int>> path_patches_;             // by path: the patches it bounds
  std::vector<std::vector<std::uint32_t>> path_classes_;  // colour_paths
  std::array<std::size_t, 2> next_{};                     // by side: the collapses not yet undone
  std::vector<std::vector<std::uint32_t>> stamp_;
  std::vector<std::uint32_t> query_;  // by patch
  CoarseToFineResult result_;
  Stopwatch level_clock_;  // since the current level began (its splits' seconds)
  mutable Stopwatch since_report_;  // since the last progress line
};

}  // namespace

CoarseToFineResult optimize_coarse_to_fine(const MeshPartition& partition,
                                           const std::array<ConstrainedSimplification, 2>& simplified,
                                           const CoarseToFineOptions& options) {
  // The unoptimized map (every vertex at its recorded place) first, for comparison.
  const double unoptimized = CoarseToFine(partition, simplified, options, false).run().stretch_unoptimized;
  CoarseToFineResult result = CoarseToFine(partition, simplified, options, true).run();
  result.stretch_unoptimized = unoptimized;
  return result;
}

}  // namespace ism
