#include "algorithms/parameterization/area_preserving.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "kernel/boundary_loops.h"
#include "algorithms/parameterization/linear_map.h"
#include "kernel/predicates.h"

namespace ism {
namespace {

constexpr std::size_t max_candidates = 8;

struct Patch {
  std::vector<Face_index> faces;
  std::vector<Vertex_index> cycle;  // counterclockwise, every vertex placed
};

double edge_length(const Mesh& m, Vertex_index a, Vertex_index b) {
  return std::sqrt(CGAL::squared_distance(m.point(a), m.point(b)));
}

double face_area(const Mesh& m, Face_index f) {
  const Halfedge_index h = m.halfedge(f);
  return std::sqrt(CGAL::squared_area(m.point(m.source(h)), m.point(m.target(h)), m.point(m.target(m.next(h)))));
}

double polygon_area(const std::vector<Point_2>& p) {
  double twice = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Point_2& a = p[k];
    const Point_2& b = p[(k + 1) % p.size()];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return twice / 2;
}

class DivideAndConquer {
 public:
  DivideAndConquer(const Mesh& mesh, std::vector<Point_2>& uv, std::vector<bool>& placed)
      : mesh_(mesh), uv_(uv), placed_(placed), patch_of_(mesh.number_of_faces(), -1),
        on_cycle_(mesh.number_of_vertices(), -1) {}

  // Splits `patch`, or returns false when no valid chord exists.
  bool split(const Patch& patch, Patch& left, Patch& right) {
    const int id = ++patch_counter_;
    for (Face_index f : patch.faces) patch_of_[f.idx()] = id;
    for (std::size_t k = 0; k < patch.cycle.size(); ++k) on_cycle_[patch.cycle[k].idx()] = id;
    const std::size_t m = patch.cycle.size();
    const Vertex_index a = patch.cycle[0];
    const std::vector<Vertex_index> previous = shortest_paths_from(a, id);

    double total_area = 0;
    for (Face_index f : patch.faces) total_area += face_area(mesh_, f);
    std::vector<Point_2> polygon;
    for (Vertex_index v : patch.cycle) polygon.push_back(uv_[v.idx()]);
    const double total_polygon = polygon_area(polygon);

    double best_error = std::numeric_limits<double>::infinity();
    const std::size_t first = m / 4 + 1, last = (3 * m) / 4;
    const std::size_t step = std::max<std::size_t>(1, (last >= first ? last - first + 1 : 1) / max_candidates);
    for (std::size_t j = first; j <= last && j < m; j += step) {
      if (j < 2 || j > m - 2) continue;  // the end must not be a neighbour on the cycle
      if (!chord_is_proper(patch.cycle, j)) continue;
      std::vector<Vertex_index> path = path_to(patch.cycle[j], a, previous, id);
      if (path.empty()) continue;
      std::vector<Face_index> left_faces = faces_left_of(patch, j, path, id);
      if (left_faces.empty() || left_faces.size() == patch.faces.size()) continue;
      double left_area = 0;
      for (Face_index f : left_faces) left_area += face_area(mesh_, f);
      std::vector<Point_2> left_polygon(polygon.begin(), polygon.begin() + static_cast<long>(j) + 1);
      const double error = std::abs(left_area / total_area - polygon_area(left_polygon) / total_polygon);
      if (error < best_error) {
        best_error = error;
        left.faces = std::move(left_faces);
        left.cycle.assign(patch.cycle.begin(), patch.cycle.begin() + static_cast<long>(j) + 1);
        left.cycle.insert(left.cycle.end(), path.rbegin() + 1, path.rend() - 1);  // b -> a, inner vertices
        right.cycle.assign(patch.cycle.begin() + static_cast<long>(j), patch.cycle.end());
        right.cycle.push_back(a);
        right.cycle.insert(right.cycle.end(), path.begin() + 1, path.end() - 1);  // a -> b, inner vertices
        best_path_ = std::move(path);
      }
    }
    if (!std::isfinite(best_error)) return false;
    std::vector<char> in_left(mesh_.number_of_faces(), 0);
    for (Face_index f : left.faces) in_left[f.idx()] = 1;
    right.faces.clear();
    for (Face_index f : patch.faces) {
      if (!in_left[f.idx()]) right.faces.push_back(f);
    }
    place_on_chord(best_path_);
    return true;
  }

 private:
  // A chord a = cycle[0] -> b = cycle[j] is proper when cycle vertices lie strictly on
  // both of its sides, so both halves have positive area (exact test).
  bool chord_is_proper(const std::vector<Vertex_index>& cycle, std::size_t j) const {
    const Point_2& pa = uv_[cycle[0].idx()];
    const Point_2& pb = uv_[cycle[j].idx()];
    bool right_side = false, left_side = false;
    for (std::size_t k = 1; k < cycle.size(); ++k) {
      if (k == j) continue;
      const Orientation o = orientation_2(pa, pb, uv_[cycle[k].idx()]);
      if (k < j && o == Orientation::negative) right_side = true;
      if (k > j && o == Orientation::positive) left_side = true;
    }
    return right_side && left_side;
  }

  // Dijkstra from a over the patch's edges; inner path vertices must be interior to
  // the patch (not on its cycle).
  std::vector<Vertex_index> shortest_paths_from(Vertex_index a, int id) {
    std::vector<double> distance(mesh_.number_of_vertices(), std::numeric_limits<double>::infinity());
    std::vector<Vertex_index> previous(mesh_.number_of_vertices(), Mesh::null_vertex());
    using Item = std::pair<double, std::uint32_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    distance[a.idx()] = 0;
    queue.push({0, a.idx()});
    while (!queue.empty()) {
      const auto [d, index] = queue.top();
      queue.pop();
      const Vertex_index v(index);
      if (d > distance[index]) continue;
      if (v != a && on_cycle_[index] == id) continue;  // paths end at the cycle
      for (Halfedge_index h : CGAL::halfedges_around_source(v, mesh_)) {
        if (!edge_in_patch(h, id)) continue;
        const Vertex_index u = mesh_.target(h);
        const double nd = d + edge_length(mesh_, v, u);
        if (nd < distance[u.idx()]) {
          distance[u.idx()] = nd;
          previous[u.idx()] = v;
          queue.push({nd, u.idx()});
        }
      }
    }
    return previous;
  }

  bool edge_in_patch(Halfedge_index h, int id) const {
    for (Halfedge_index g : {h, mesh_.opposite(h)}) {
      if (!mesh_.is_border(g) && patch_of_[mesh_.face(g).idx()] == id) return true;
    }
    return false;
  }

  // The path a -> ... -> b, or empty when b's predecessor chain is not a proper cut
  // (no inner vertex and b not joined to a by an interior edge).
  std::vector<Vertex_index> path_to(Vertex_index b, Vertex_index a, const std::vector<Vertex_index>& previous,
                                    int id) const {
    std::vector<Vertex_index> path{b};
    Vertex_index v = b;
    while (v != a) {
      v = previous[v.idx()];
      if (v == Mesh::null_vertex()) return {};
      path.push_back(v);
    }
    std::reverse(path.begin(), path.end());
    if (path.size() == 2) {
      // A direct edge between two cycle vertices that are not neighbours on the cycle
      // is an interior edge of the patch (a disk): a valid cut.
      const auto h = CGAL::halfedge(a, b, mesh_);
      if (!h.second || !edge_in_patch(h.first, id)) return {};
    }
    return path;
  }

  std::vector<Face_index> faces_left_of(const Patch& patch, std::size_t j, const std::vector<Vertex_index>& path,
                                        int id) {
    const int mark = ++fill_counter_;
    if (fill_mark_.size() < mesh_.number_of_faces()) fill_mark_.assign(mesh_.number_of_faces(), 0);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> cut;
    for (std::size_t k = 0; k + 1 < path.size(); ++k) {
      cut.emplace_back(std::min(path[k].idx(), path[k + 1].idx()), std::max(path[k].idx(), path[k + 1].idx()));
    }
    std::sort(cut.begin(), cut.end());
    const auto is_cut = [&](Halfedge_index h) {
      const std::uint32_t s = mesh_.source(h).idx(), t = mesh_.target(h).idx();
      return std::binary_search(cut.begin(), cut.end(), std::make_pair(std::min(s, t), std::max(s, t)));
    };
    std::vector<Face_index> faces, stack;
    for (std::size_t k = 0; k < j; ++k) {
      const auto h = CGAL::halfedge(patch.cycle[k], patch.cycle[k + 1], mesh_);
      if (!h.second || mesh_.is_border(h.first)) continue;
      const Face_index f = mesh_.face(h.first);
      if (patch_of_[f.idx()] == id && fill_mark_[f.idx()] != mark) {
        fill_mark_[f.idx()] = mark;
        stack.push_back(f);
      }
    }
    while (!stack.empty()) {
      const Face_index f = stack.back();
      stack.pop_back();
      faces.push_back(f);
      for (Halfedge_index h : CGAL::halfedges_around_face(mesh_.halfedge(f), mesh_)) {
        const Halfedge_index o = mesh_.opposite(h);
        if (mesh_.is_border(o) || is_cut(h)) continue;
        const Face_index g = mesh_.face(o);
        if (patch_of_[g.idx()] != id || fill_mark_[g.idx()] == mark) continue;
        // Do not leave the patch through its own cycle edges.
        if (on_cycle_[mesh_.source(h).idx()] == id && on_cycle_[mesh_.target(h).idx()] == id &&
            !edge_in_patch_twice(h, id)) continue;
        fill_mark_[g.idx()] = mark;
        stack.push_back(g);
      }
    }
    return faces;
  }

  bool edge_in_patch_twice(Halfedge_index h, int id) const {
    const Halfedge_index o = mesh_.opposite(h);
    return !mesh_.is_border(h) && !mesh_.is_border(o) && patch_of_[mesh_.face(h).idx()] == id &&
           patch_of_[mesh_.face(o).idx()] == id;
  }

  void place_on_chord(const std::vector<Vertex_index>& path) {
    double total = 0;
    for (std::size_t k = 0; k + 1 < path.size(); ++k) total += edge_length(mesh_, path[k], path[k + 1]);
    const Point_2 pa = uv_[path.front().idx()], pb = uv_[path.back().idx()];
    double s = 0;
    for (std::size_t k = 1; k + 1 < path.size(); ++k) {
      s += edge_length(mesh_, path[k - 1], path[k]);
      const double t = s / total;
      uv_[path[k].idx()] = Point_2(pa.x() + t * (pb.x() - pa.x()), pa.y() + t * (pb.y() - pa.y()));
      placed_[path[k].idx()] = true;
    }
  }

  const Mesh& mesh_;
  std::vector<Point_2>& uv_;
  std::vector<bool>& placed_;
  std::vector<int> patch_of_;
  std::vector<int> on_cycle_;
  std::vector<int> fill_mark_;
  std::vector<Vertex_index> best_path_;
  int patch_counter_ = 0;
  int fill_counter_ = 0;
};

bool has_interior_vertex(const Mesh& mesh, const Patch& patch, const std::vector<bool>& placed) {
  for (Face_index f : patch.faces) {
    for (Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      if (!placed[v.idx()]) return true;
    }
  }
  return false;
}

}  // namespace

std::vector<Point_2> area_preserving_map(const Mesh& mesh, const std::vector<Point_2>& fixed,
                                         const std::vector<bool>& is_fixed) {
  std::vector<Point_2> uv = fixed;
  std::vector<bool> placed = is_fixed;
  DivideAndConquer splitter(mesh, uv, placed);
  std::vector<Patch> todo(1);
  for (Face_index f : mesh.faces()) todo[0].faces.push_back(f);
  todo[0].cycle = boundary_loops(mesh).at(0);
  while (!todo.empty()) {
    Patch patch = std::move(todo.back());
    todo.pop_back();
    if (!has_interior_vertex(mesh, patch, placed)) continue;
    Patch left, right;
    if (splitter.split(patch, left, right)) {
      todo.push_back(std::move(left));
      todo.push_back(std::move(right));
    }
    // Otherwise the patch's interior is left to the uniform solve below.
  }
  if (std::find(placed.begin(), placed.end(), false) != placed.end()) {
    const EdgeWeights uniform = edge_weights(mesh, WeightScheme::uniform);
    LinearMapResult rest = solve_linear_map(mesh, uniform, true, uv, placed);
    if (rest.solved) uv = std::move(rest.uv);
  }
  return uv;
}

}  // namespace ism
