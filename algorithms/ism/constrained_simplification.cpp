#include "algorithms/ism/constrained_simplification.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <tuple>

#include "kernel/error.h"
#include "kernel/predicates.h"

namespace ism {
namespace {

constexpr std::uint32_t none = 0xffffffffu;

// Garland-Heckbert quadric: the symmetric 4x4 matrix sum_f area_f [n d]^T [n d].
struct Quadric {
  std::array<double, 10> q{};  // upper triangle: xx xy xz xw yy yz yw zz zw ww

  void add_plane(double a, double b, double c, double d, double weight) {
    const double p[4] = {a, b, c, d};
    int k = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i; j < 4; ++j) q[k++] += weight * p[i] * p[j];
  }
  void add(const Quadric& o) {
    for (int k = 0; k < 10; ++k) q[k] += o.q[k];
  }
  double evaluate(const Point_3& p) const {
    const double v[4] = {p.x(), p.y(), p.z(), 1.0};
    double sum = 0;
    int k = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i; j < 4; ++j) sum += (i == j ? 1.0 : 2.0) * q[k++] * v[i] * v[j];
    return sum;
  }
};

struct Candidate {
  double cost;
  std::uint32_t removed, kept, version;
  bool operator>(const Candidate& o) const {
    return std::tie(cost, removed, kept) > std::tie(o.cost, o.removed, o.kept);
  }
};

class Simplifier {
 public:
  Simplifier(const MeshPartition& partition, int side, const SimplificationOptions& options)
      : options_(options), level_({}, 0) {
    const PartitionSide& s = partition.side[side];
    const Mesh& mesh = s.refined;
    out_.pm.points = mesh_points(mesh);
    for (const Triangle& t : mesh_triangles(mesh)) out_.pm.faces.push_back({t[0], t[1], t[2]});
    out_.face_patch = s.face_patch;
    const std::size_t n = out_.pm.points.size();
    out_.vertex_feature.assign(n, -1);
    for (std::size_t f = 0; f < s.feature_vertex.size(); ++f) out_.vertex_feature[s.feature_vertex[f]] = static_cast<int>(f);
    path_prev_.assign(n, none);
    path_next_.assign(n, none);
    on_path_.assign(n, 0);
    for (const std::vector<std::uint32_t>& chain : s.path_vertices) {
      for (std::size_t i = 1; i + 1 < chain.size(); ++i) {
        on_path_[chain[i]] = 1;
        path_prev_[chain[i]] = chain[i - 1];
        path_next_[chain[i]] = chain[i + 1];
      }
    }
    level_ = MeshLevel(out_.pm.faces, n);
    quadric_.assign(n, Quadric{});
    for (const FaceCorners& f : out_.pm.faces) {
      const Point_3 &p = point(f[0]), &q = point(f[1]), &r = point(f[2]);
      const Vector_3 normal = CGAL::cross_product(q - p, r - p);
      const double length = std::sqrt(normal.squared_length());
      if (!(length > 0)) continue;
      const double a = normal.x() / length, b = normal.y() / length, c = normal.z() / length;
      const double d = -(a * p.x() + b * p.y() + c * p.z());
      for (const std::uint32_t v : f) quadric_[v].add_plane(a, b, c, d, length / 2);
    }
    version_.assign(n, 0);
  }

  ConstrainedSimplification run() {
    const std::size_t removable = count_removable();
    for (const bool strict : {true, false}) {
      if (!strict && !options_.relax_when_stuck) break;
      strict_ = strict;
      for (std::uint32_t v = 0; v < version_.size(); ++v) schedule(v);
      while (!queue_.empty()) {
        const Candidate c = queue_.top();
        queue_.pop();
        if (c.version != version_[c.removed] || !level_.vertex_alive(c.removed)) continue;
        try_collapse(c.removed);
      }
      if (count_removable() == 0) break;
      report(std::string(strict ? "strict" : "relaxed") + " collapses stalled with " +
             std::to_string(count_removable()) + " of " + std::to_string(removable) + " vertices left");
    }
    out_.remaining_vertices = count_removable();
    out_.reached_base = out_.remaining_vertices == 0;
    return std::move(out_);
  }

 private:
  const Point_3& point(std::uint32_t v) const { return out_.pm.points[v]; }
  bool is_feature(std::uint32_t v) const { return out_.vertex_feature[v] >= 0; }

  void report(const std::string& line) const {
    if (options_.progress) options_.progress(line);
  }

  std::size_t count_removable() const {
    std::size_t k = 0;
    for (std::uint32_t v = 0; v < version_.size(); ++v) k += level_.vertex_alive(v) && !is_feature(v);
    return k;
  }


  // The vertices v may collapse into: its path neighbours, or any neighbour for a patch vertex.
  std::vector<std::uint32_t> targets(std::uint32_t u) const {
    if (is_feature(u)) return {};
    if (on_path_[u]) {
      if (path_prev_[u] == none || path_next_[u] == none)
        throw PreconditionError("simplify_to_base: path vertex " + std::to_string(u) + " lost a path neighbour");
      return {path_prev_[u], path_next_[u]};
    }
    return level_.neighbours(u);
  }

  double cost(std::uint32_t u, std::uint32_t v) const {
    Quadric q = quadric_[u];
    q.add(quadric_[v]);
    return q.evaluate(point(v));
  }

  std::vector<Candidate> ranked_targets(std::uint32_t u) const {
    std::vector<Candidate> out;
    for (const std::uint32_t v : targets(u)) out.push_back({cost(u, v), u, v, version_[u]});
    std::sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) { return b > a; });
    return out;
  }

  void schedule(std::uint32_t u) {
    if (!level_.vertex_alive(u) || is_feature(u)) return;
    const std::vector<Candidate> ranked = ranked_targets(u);
    if (!ranked.empty()) queue_.push(ranked.front());
  }

  // The collapse u -> v as a VertexSplit, or nothing when a rule forbids it.
  std::optional<VertexSplit> plan(std::uint32_t u, std::uint32_t v) {
    VertexSplit s;
    s.removed = u;
    s.kept = v;
    std::vector<std::uint32_t> opposite;  // third corners of the faces holding u and v
    for (const std::uint32_t f : level_.incident_faces(u)) {
      const FaceCorners& c = level_.faces()[f];
      const bool has_v = c[0] == v || c[1] == v || c[2] == v;
      if (has_v) {
        s.removed_faces.push_back({f, c});
        for (const std::uint32_t w : c)
          if (w != u && w != v) opposite.push_back(w);
      } else {
        for (std::uint8_t k = 0; k < 3; ++k)
          if (c[k] == u) s.changed_corners.push_back({f, k});
      }
    }
    auto reject = [](std::size_t& counter) {
      ++counter;
      return std::nullopt;
    };
    ConstrainedSimplification::Rejections& r = out_.rejected;
    if (s.removed_faces.empty() || s.removed_faces.size() > 2) return reject(r.not_an_edge);
    // Link condition: the common neighbours of u and v are exactly the opposite corners.
    std::vector<std::uint32_t> nu = level_.neighbours(u), nv = level_.neighbours(v), common;
    std::set_intersection(nu.begin(), nu.end(), nv.begin(), nv.end(), std::back_inserter(common));
    std::sort(opposite.begin(), opposite.end());
    if (common != opposite) return reject(r.link_condition);
    // A boundary edge has one face; an interior edge between two boundary vertices
    // would pinch the surface (u is on the boundary only inside a boundary path, whose
    // edges are boundary edges, so this guards v's side).
    if (s.removed_faces.size() == 2 && is_boundary_vertex(u) && is_boundary_vertex(v)) return reject(r.boundary_pinch);
    // No face may flip; in the relaxed phase a coarse face may flip or become flat (the
    // levels are the charts' bookkeeping, the final map is certified in its own right).
    for (const VertexSplit::ChangedCorner& c : s.changed_corners) {
      const FaceCorners& before = level_.faces()[c.face];
      FaceCorners after = before;
      after[c.slot] = v;
      if (normal_agreement_3(point(before[0]), point(before[1]), point(before[2]), point(after[0]), point(after[1]),
                             point(after[2])) == Orientation::positive)
        continue;
      if (strict_) return reject(r.normal_flip);
      s.flips_normal = true;
    }
    s.place = place_of(s);
    return s;
  }

  bool is_boundary_vertex(std::uint32_t v) const {
    // v is on the boundary when some edge at v has one face.
    std::vector<std::uint32_t> ends;
    for (const std::uint32_t f : level_.incident_faces(v))
      for (const std::uint32_t w : level_.faces()[f])
        if (w != v) ends.push_back(w);
    std::sort(ends.begin(), ends.end());
    for (std::size_t i = 0; i < ends.size();) {
      std::size_t j = i;
      while (j < ends.size() && ends[j] == ends[i]) ++j;
      if (j - i == 1) return true;
      i = j;
    }
    return false;
  }

  // Where the removed vertex lies on the level after the collapse.
  SurfacePoint place_of(const VertexSplit& s) const {
    const std::uint32_t u = s.removed, v = s.kept;
    if (on_path_[u]) {
      // On the path's new edge (v, w) at u's arc-length fraction.
      const std::uint32_t w = path_prev_[u] == v ? path_next_[u] : path_prev_[u];
      const double to_v = std::sqrt(CGAL::squared_distance(point(u), point(v)));
      const double to_w = std::sqrt(CGAL::squared_distance(point(u), point(w)));
      const double t = to_v + to_w > 0 ? to_v / (to_v + to_w) : 0.5;
      // The faces holding v and w after the collapse: changed faces of u (u became v)
      // and v's faces that survive; the smallest id, for determinism.
      std::vector<std::pair<std::uint32_t, FaceCorners>> after;
      for (const VertexSplit::ChangedCorner& c : s.changed_corners) {
        FaceCorners corners = level_.faces()[c.face];
        corners[c.slot] = v;
        after.emplace_back(c.face, corners);
      }
      for (const std::uint32_t f : level_.incident_faces(v)) {
        const bool removed = std::any_of(s.removed_faces.begin(), s.removed_faces.end(),
                                         [f](const VertexSplit::RemovedFace& r) { return r.face == f; });
        if (!removed) after.emplace_back(f, level_.faces()[f]);
      }
      std::sort(after.begin(), after.end());
      for (const auto& [face, corners] : after) {
        std::array<double, 3> weights{0, 0, 0};
        bool has_w = false;
        for (int k = 0; k < 3; ++k) {
          if (corners[k] == v) weights[k] = 1 - t;
          if (corners[k] == w) {
            weights[k] = t;
            has_w = true;
          }
        }
        if (has_w) return SurfacePoint::in_face(Face_index(face), weights[0], weights[1], weights[2]);
      }
      throw PreconditionError("simplify_to_base: no face holds the new path edge of vertex " + std::to_string(u));
    }
    return chart_place(s);
  }

  // u's one-ring in its polar chart (u at the origin), the new faces (v, x_i, x_i+1) in
  // the chart, and u's barycentric weights in the one that holds the origin.
  SurfacePoint chart_place(const VertexSplit& s) const {
    const std::uint32_t u = s.removed, v = s.kept;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> arcs;  // a -> b for each face (u, a, b)
    for (const std::uint32_t f : level_.incident_faces(u)) {
      const FaceCorners& c = level_.faces()[f];
      for (int k = 0; k < 3; ++k)
        if (c[k] == u) arcs.emplace_back(c[(k + 1) % 3], c[(k + 2) % 3]);
    }
    std::sort(arcs.begin(), arcs.end());
    std::vector<std::uint32_t> ring{v};
    for (std::size_t guard = 0; guard < arcs.size(); ++guard) {
      const auto it = std::lower_bound(arcs.begin(), arcs.end(), std::make_pair(ring.back(), 0u));
      if (it == arcs.end() || it->first != ring.back()) break;
      if (it->second == v) break;
      ring.push_back(it->second);
    }
    std::vector<double> angle(ring.size() + 1, 0.0);
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Vector_3 e0 = point(ring[i]) - point(u), e1 = point(ring[(i + 1) % ring.size()]) - point(u);
      angle[i + 1] = angle[i] + std::atan2(std::sqrt(CGAL::cross_product(e0, e1).squared_length()), e0 * e1);
    }
    const double scale = angle.back() > 0 ? 2 * M_PI / angle.back() : 1.0;
    std::vector<Point_2> chart;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const double r = std::sqrt(CGAL::squared_distance(point(ring[i]), point(u)));
      chart.emplace_back(r * std::cos(scale * angle[i]), r * std::sin(scale * angle[i]));
    }
    const Point_2 origin(0, 0);
    auto chart_of = [&](std::uint32_t w) {
      for (std::size_t i = 0; i < ring.size(); ++i)
        if (ring[i] == w) return chart[i];
      return origin;
    };
    // The new face that holds the origin, decided exactly on the chart's doubles (the
    // first by face id); its weights are the sub-triangle areas, clamped at 0. When no
    // face holds it (the chart of a non-convex ring), the face whose smallest weight
    // relative to its area is largest, weights clamped: an initial place only, which
    // the coarse-to-fine optimization moves and certifies before anything is kept.
    std::optional<SurfacePoint> best;
    double best_score = -HUGE_VAL;
    for (const VertexSplit::ChangedCorner& c : s.changed_corners) {
      FaceCorners after = level_.faces()[c.face];
      after[c.slot] = v;
      const Point_2 p[3] = {chart_of(after[0]), chart_of(after[1]), chart_of(after[2])};
      bool holds = true;
      std::array<double, 3> w{};
      for (int k = 0; k < 3; ++k) {
        const Point_2 &a = p[(k + 1) % 3], &b = p[(k + 2) % 3];
        holds = holds && orientation_2(a, b, origin) != Orientation::negative;
        w[k] = 0.5 * ((b.x() - a.x()) * (origin.y() - a.y()) - (b.y() - a.y()) * (origin.x() - a.x()));
      }
      const std::array<double, 3> clamped{std::max(w[0], 0.0), std::max(w[1], 0.0), std::max(w[2], 0.0)};
      const SurfacePoint place = clamped[0] + clamped[1] + clamped[2] > 0
                                     ? SurfacePoint::in_face(Face_index(c.face), clamped[0], clamped[1], clamped[2])
                                     : SurfacePoint::in_face(Face_index(c.face), 1, 1, 1);
      if (holds) return place;
      const double total = std::abs(w[0] + w[1] + w[2]);
      const double score = total > 0 ? std::min({w[0], w[1], w[2]}) / total : -HUGE_VAL;
      if (!best || score > best_score) {
        best_score = score;
        best = place;
      }
    }
    return *best;
  }

  void try_collapse(std::uint32_t u) {
    for (const Candidate& c : ranked_targets(u)) {
      std::optional<VertexSplit> s = plan(u, c.kept);
      if (!s) continue;
      apply(std::move(*s));
      return;
    }
    // Blocked until a neighbour changes (its collapse bumps u's version).
  }

  void apply(VertexSplit s) {
    const std::uint32_t u = s.removed, v = s.kept;
    level_.collapse(s);
    quadric_[v].add(quadric_[u]);
    if (on_path_[u]) {
      const std::uint32_t w = path_prev_[u] == v ? path_next_[u] : path_prev_[u];
      // Relink the path around u: w - u - v becomes w - v.
      if (on_path_[v]) (path_prev_[v] == u ? path_prev_[v] : path_next_[v]) = w;
      if (on_path_[w]) (path_prev_[w] == u ? path_prev_[w] : path_next_[w]) = v;
    }
    (s.flips_normal ? out_.relaxed_collapses : out_.strict_collapses) += 1;
    out_.pm.collapses.push_back(std::move(s));
    ++version_[u];
    ++version_[v];
    schedule(v);
    for (const std::uint32_t w : level_.neighbours(v)) {
      ++version_[w];
      schedule(w);
    }
    const std::size_t done = out_.pm.collapses.size();
    if (done % 20000 == 0) report(std::to_string(done) + " collapses");
  }

  SimplificationOptions options_;
  ConstrainedSimplification out_;
  MeshLevel level_;
  std::vector<Quadric> quadric_;
  std::vector<std::uint32_t> path_prev_, path_next_, version_;
  std::vector<char> on_path_;
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<Candidate>> queue_;
  bool strict_ = true;
};

}  // namespace

ConstrainedSimplification simplify_to_base(const MeshPartition& partition, int side,
                                           const SimplificationOptions& options) {
  if (side != 0 && side != 1) throw PreconditionError("simplify_to_base: side must be 0 (A) or 1 (B)");
  return Simplifier(partition, side, options).run();
}

std::optional<std::vector<FaceCorners>> base_faces_by_patch(const ConstrainedSimplification& s,
                                                            std::size_t patches) {
  if (!s.reached_base) return std::nullopt;
  const MeshLevel base = level_after(s.pm, s.pm.collapses.size());
  std::vector<FaceCorners> out(patches);
  std::vector<int> count(patches, 0);
  for (const auto& [f, corners] : base.live_face_list()) {
    const int patch = s.face_patch[f];
    if (patch < 0 || static_cast<std::size_t>(patch) >= patches || ++count[patch] > 1) return std::nullopt;
    FaceCorners ids{};
    for (int k = 0; k < 3; ++k) {
      if (s.vertex_feature[corners[k]] < 0) return std::nullopt;
      ids[k] = static_cast<std::uint32_t>(s.vertex_feature[corners[k]]);
    }
    std::rotate(ids.begin(), std::min_element(ids.begin(), ids.end()), ids.end());
    out[patch] = ids;
  }
  for (const int c : count)
    if (c != 1) return std::nullopt;
  return out;
}

}  // namespace ism
