// Why tentative insertion on copies: "does this path split a network face" and "how
// many sides do the new faces have" are then read off the refined halfedge structure
// after the fact, combinatorially, instead of being predicted geometrically.
#include "algorithms/partition/consistent_partition.h"

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <queue>
#include <set>
#include <exception>
#include <stdexcept>
#include <thread>

#include "algorithms/geodesic/shortest_path.h"
#include "algorithms/partition/path_network.h"
#include "kernel/boundary_loops.h"
#include "kernel/error.h"
#include "kernel/face_barycentric.h"
#include "kernel/thread_limit.h"

namespace ism {
namespace {

struct Candidate {
  double length;  // the queue's key: A's length, or with order_by_longer_length see key()
  int i, j;
  TracedPath path;
  std::uint32_t version;
  bool b_known = false;  // order_by_longer_length: the key holds B's length too
  bool operator>(const Candidate& o) const {
    if (length != o.length) return length > o.length;
    if (i != o.i) return i > o.i;
    return j > o.j;
  }
};

struct Tracer {
  const Mesh* original[2];
  PartitionOptions options;
  NetworkSide side[2];
  double mean[2];
  double scale[2] = {1, 1};  // root of each surface's area (order_by_longer_length)
  std::vector<PartitionPath> paths;
  std::vector<int> parent;  // union-find over features
  std::uint32_t version = 0;
  std::size_t inserted = 0;
  PartitionCounters counters;
  NetworkFaces faces[2];
  SteinerGraph graph[2];
  std::uint32_t graph_version[2] = {~0u, ~0u};
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<Candidate>> queue;

  void say(const std::string& line) const {
    if (options.progress) options.progress(line);
  }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  std::size_t components() {
    std::size_t n = 0;
    for (std::size_t x = 0; x < parent.size(); ++x) n += find(static_cast<int>(x)) == static_cast<int>(x);
    return n;
  }
  const SteinerGraph& graph_of(int s) {
    if (graph_version[s] != version) {
      SteinerGraphOptions o = options.steiner;
      o.mean_edge_length = mean[s];
      std::vector<char> blocked(side[s].r.mesh.number_of_edges(), 0);
      for (std::size_t e = 0; e < blocked.size(); ++e) blocked[e] = side[s].edge_path[e] >= 0;
      graph[s] = build_steiner_graph(side[s].r.mesh, blocked, o);
      graph_version[s] = version;
    }
    return graph[s];
  }
  std::vector<std::optional<TracedPath>> trace(int s, int from, const std::vector<int>& to, const std::vector<char>* source_faces,
                                               const std::vector<char>* target_faces, bool first_only) {
    PathQuery q;
    q.source = side[s].feature_vertex[from];
    for (int t : to) q.targets.push_back(side[s].feature_vertex[t]);
    q.blocked_vertex = &side[s].vertex_network;
    q.source_faces = source_faces;
    q.target_faces = target_faces;
    q.stop_at_first_target = first_only;
    return trace_shortest_paths(graph_of(s), q);
  }

  // Kanai mode: the control mesh's edges (smaller id first) and those traced so far.
  std::set<std::pair<int, int>> control_edges, traced_edges;

  // The candidates: from every feature, the shortest paths on A to the features after
  // it. The searches only read the graph, so they run on two threads (features
  // alternating, since the first have the most targets); the queue is filled in
  // feature order afterwards, so the result does not depend on the threads.
  void regenerate() {
    queue = {};
    const int n = static_cast<int>(parent.size());
    std::vector<std::vector<int>> targets(n);
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        if (options.simplicial_network && traced_edges.count({i, j})) continue;
        if (control_edges.empty() || (control_edges.count({i, j}) && !traced_edges.count({i, j}))) targets[i].push_back(j);
      }
    graph_of(0);  // built here, before the threads read it
    std::vector<std::vector<std::optional<TracedPath>>> found(n);
    std::exception_ptr failed[2];
    const auto search = [&](int first) {
      try {
        for (int i = first; i < n; i += 2)
          if (!targets[i].empty()) found[i] = trace(0, i, targets[i], nullptr, nullptr, false);
      } catch (...) {
        failed[first] = std::current_exception();
      }
    };
    if (const ThreadReservation second(1); second.count() == 1) {
      std::thread other(search, 1);
      search(0);
      other.join();
    } else {
      search(0);
      search(1);
    }
    for (const std::exception_ptr& e : failed)
      if (e) std::rethrow_exception(e);
    for (int i = 0; i < n; ++i)
      for (std::size_t k = 0; k < targets[i].size(); ++k) {
        if (!found[i][k]) continue;
        ++counters.candidates;
        queue.push({key(*found[i][k]), i, targets[i][k], *found[i][k], version});
      }
  }

  bool stale(const Candidate& c) const {
    const RefinedMesh& r = side[0].r;
    for (std::size_t k = 0; k < c.path.faces.size(); ++k) {
      if (c.path.faces[k] != Face_index()) {
        if (r.face_stamp[c.path.faces[k].idx()] > c.version) return true;
      } else {
        for (Halfedge_index h : {c.path.along[k], r.mesh.opposite(c.path.along[k])}) {
          const Face_index f = r.mesh.face(h);
          if (f != Face_index() && r.face_stamp[f.idx()] > c.version) return true;
        }
        if (side[0].edge_path[r.mesh.edge(c.path.along[k]).idx()] >= 0) return true;
      }
    }
    for (std::size_t k = 1; k + 1 < c.path.points.size(); ++k) {
      if (const auto* v = std::get_if<SurfacePoint::OnVertex>(&c.path.points[k].where)) {
        if (side[0].vertex_network[v->vertex.idx()]) return true;
      }
    }
    return false;
  }

  // The face a path uses at its source (end = false) or target (end = true).
  Face_index end_face(int s, const TracedPath& p, bool end) const {
    const std::size_t k = end ? p.faces.size() - 1 : 0;
    if (p.faces[k] != Face_index()) return p.faces[k];
    const Mesh& m = side[s].r.mesh;
    const Face_index f = m.face(p.along[k]);
    return f != Face_index() ? f : m.face(m.opposite(p.along[k]));
  }

  static std::size_t thin_faces(const NetworkFaces& nf) {
    std::size_t n = 0;
    for (const NetworkFace& f : nf.faces) n += f.is_disk() && f.sides() < 3;
    return n;
  }
  static bool all_disks(const NetworkFaces& nf) {
    return std::all_of(nf.faces.begin(), nf.faces.end(), [](const NetworkFace& f) { return f.is_disk(); });
  }
  bool finished() {
    if (components() != 1) return false;
    for (const auto& e : control_edges) {
      if (!traced_edges.count(e)) return false;
    }
    for (int s = 0; s < 2; ++s) {
      for (const NetworkFace& f : faces[s].faces) {
        if (!f.is_disk() || (control_edges.empty() && f.sides() != 3)) return false;
      }
    }
    return true;
  }

  // Kanai mode: every tile's corner cycle is one control face's, up to rotation.
  std::string compare_with_control(const MeshPartition& p, const std::vector<std::vector<std::uint32_t>>& control) const {
    std::multiset<std::vector<std::uint32_t>> want, got;
    const auto canonical = [](std::vector<std::uint32_t> c) {
      std::vector<std::uint32_t> best = c;
      for (std::size_t k = 0; k < c.size(); ++k) {
        std::rotate(c.begin(), c.begin() + 1, c.end());
        best = std::min(best, c);
      }
      return best;
    };
    for (const auto& f : control) want.insert(canonical(f));
    for (const PartitionPatch& patch : p.patches) got.insert(canonical(patch.corners));
    return want == got ? std::string() : "the tiles are not the partition control mesh's faces";
  }

  void commit_path(int i, int j, NetworkSide&& a, NetworkSide&& b, bool boundary) {
    // Boundary paths come one loop piece at a time: faces are read once the loops are closed.
    side[0] = std::move(a);
    side[1] = std::move(b);
    ++version;
    for (int s = 0; s < 2; ++s) {
      RefinedMesh& r = side[s].r;
      for (Halfedge_index h : side[s].path_halfedges.back()) {
        for (Halfedge_index x : {h, r.mesh.opposite(h)}) {
          if (r.mesh.face(x) != Face_index()) r.face_stamp[r.mesh.face(x).idx()] = version;
        }
      }
      if (!boundary) faces[s] = network_faces(side[s]);
    }
    paths.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), boundary});
    parent[find(i)] = find(j);
    traced_edges.insert({std::min(i, j), std::max(i, j)});
  }

  // The queue's key of a path traced on A.
  double key(const TracedPath& on_a) const {
    return options.order_by_longer_length ? on_a.length / scale[0] : on_a.length;
  }

  // B's path of candidate c (fresh on A) in the current network: the shortest, or the
  // shortest inside the sectors A's path uses at its two ends when the free one leaves
  // them (counted when `count`).
  std::optional<TracedPath> trace_on_b(const Candidate& c, bool count) {
    const Vertex_index va = side[0].feature_vertex[c.i], vb = side[0].feature_vertex[c.j];
    const auto key_i = sector_of(side[0], va, end_face(0, c.path, false));
    const auto key_j = sector_of(side[0], vb, end_face(0, c.path, true));
    const Vertex_index wa = side[1].feature_vertex[c.i], wb = side[1].feature_vertex[c.j];
    std::optional<TracedPath> on_b = trace(1, c.i, {c.j}, nullptr, nullptr, true)[0];
    if (on_b && !(sector_of(side[1], wa, end_face(1, *on_b, false)) == key_i &&
                  sector_of(side[1], wb, end_face(1, *on_b, true)) == key_j)) {
      if (count) ++counters.sector_mismatch;
      const std::vector<char> si = sector_faces(side[1], wa, key_i), sj = sector_faces(side[1], wb, key_j);
      on_b = trace(1, c.i, {c.j}, &si, &sj, true)[0];
    }
    return on_b;
  }

  // order_by_longer_length: candidate c (fresh on A, popped) goes back into the queue
  // keyed by the longer of its two scaled lengths when that exceeds the next
  // candidate's key; true when it did. Once back, it is tried when next popped (B's
  // path is traced anew then, in the network as it has grown).
  bool defer_by_b(Candidate& c) {
    if (!options.order_by_longer_length || c.b_known) return false;
    const std::optional<TracedPath> on_b = trace_on_b(c, false);
    if (!on_b) return false;  // try_candidate counts it
    const double longer = std::max(c.path.length / scale[0], on_b->length / scale[1]);
    if (queue.empty() || !(longer > queue.top().length)) return false;
    c.length = longer;
    c.b_known = true;
    queue.push(c);
    ++counters.deferred_by_b;
    return true;
  }

  // Tries candidate c (fresh on A). Returns true when accepted.
  bool try_candidate(const Candidate& c) {
    const bool tree = components() == 1;
    if (!tree && find(c.i) == find(c.j)) {
      ++counters.rejected_cycle_before_tree;
      return false;
    }
    if (options.simplicial_network && traced_edges.count({std::min(c.i, c.j), std::max(c.i, c.j)})) {
      ++counters.rejected_double_path;
      return false;
    }
    // A first: most rejections are decided on A alone, before B is traced or copied.
    const int id = static_cast<int>(paths.size());
    NetworkSide copy[2] = {side[0], NetworkSide()};
    NetworkFaces after[2];
    const auto insert_and_check = [&](int s, const TracedPath& traced) {
      const InsertedPath ins = insert_path(copy[s].r, *original[s], traced, version + 1);
      if (!ins.ok) {
        ++counters.rejected_self_crossing;
        return false;
      }
      add_network_path(copy[s], id, ins.halfedges);
      after[s] = network_faces(copy[s]);
      const bool splits = after[s].faces.size() > faces[s].faces.size();
      if (splits && (!tree || !all_disks(faces[s]))) {
        ++counters.rejected_separating;
        return false;
      }
      if (splits && (!all_disks(after[s]) || thin_faces(after[s]) > thin_faces(faces[s]))) {
        ++counters.rejected_face_shape;
        return false;
      }
      return true;
    };
    if (!insert_and_check(0, c.path)) return false;
    std::optional<TracedPath> on_b = trace_on_b(c, true);
    if (!on_b) {
      ++counters.rejected_no_path_b;
      return false;
    }
    copy[1] = side[1];
    if (!insert_and_check(1, *on_b)) return false;
    if (after[0].faces.size() - faces[0].faces.size() != after[1].faces.size() - faces[1].faces.size()) {
      ++counters.rejected_separating;
      return false;
    }
    commit_path(c.i, c.j, std::move(copy[0]), std::move(copy[1]), false);
    ++counters.accepted;
    return true;
  }

  // Boundary loops become paths between the features on them.
  void add_boundary_paths() {
    std::vector<std::vector<Vertex_index>> loops[2];
    for (int s = 0; s < 2; ++s) loops[s] = boundary_loops(side[s].r.mesh);
    if (loops[0].size() != loops[1].size()) throw PreconditionError("the meshes have different numbers of boundary loops");
    // Loops of A matched to loops of B: through a shared feature, else by decreasing size.
    std::vector<int> match(loops[0].size(), -1);
    std::vector<char> used(loops[1].size(), 0);
    const auto loop_of = [&](int s, Vertex_index v) -> int {
      for (std::size_t l = 0; l < loops[s].size(); ++l) {
        if (std::find(loops[s][l].begin(), loops[s][l].end(), v) != loops[s][l].end()) return static_cast<int>(l);
      }
      return -1;
    };
    for (std::size_t f = 0; f < side[0].feature_vertex.size(); ++f) {
      const int la = loop_of(0, side[0].feature_vertex[f]), lb = loop_of(1, side[1].feature_vertex[f]);
      if ((la < 0) != (lb < 0)) throw PreconditionError("feature " + std::to_string(f) + " is on a boundary of one mesh only");
      if (la < 0) continue;
      if ((match[la] >= 0 && match[la] != lb) || (match[la] < 0 && used[lb])) {
        throw PreconditionError("feature " + std::to_string(f) + " puts boundary loops in different correspondence");
      }
      match[la] = lb;
      used[lb] = 1;
    }
    std::vector<int> free_a, free_b;
    for (std::size_t l = 0; l < loops[0].size(); ++l) {
      if (match[l] < 0) free_a.push_back(static_cast<int>(l));
      if (!used[l]) free_b.push_back(static_cast<int>(l));
    }
    const auto by_size = [](const std::vector<std::vector<Vertex_index>>& ls) {
      return [&ls](int x, int y) { return ls[x].size() != ls[y].size() ? ls[x].size() > ls[y].size() : x < y; };
    };
    std::sort(free_a.begin(), free_a.end(), by_size(loops[0]));
    std::sort(free_b.begin(), free_b.end(), by_size(loops[1]));
    for (std::size_t k = 0; k < free_a.size(); ++k) {
      match[free_a[k]] = free_b[k];
      add_feature(side[0], loops[0][free_a[k]].front());
      add_feature(side[1], loops[1][free_b[k]].front());
      parent.push_back(static_cast<int>(parent.size()));
      ++inserted;
    }
    for (std::size_t la = 0; la < loops[0].size(); ++la) {
      // The features along each loop, in loop order; B must list the same ones in the same order.
      std::vector<std::pair<std::size_t, int>> along[2];
      const std::vector<Vertex_index>* loop[2] = {&loops[0][la], &loops[1][match[la]]};
      for (int s = 0; s < 2; ++s) {
        for (std::size_t k = 0; k < loop[s]->size(); ++k) {
          const int f = side[s].vertex_feature[(*loop[s])[k].idx()];
          if (f >= 0) along[s].push_back({k, f});
        }
      }
      std::vector<int> fa, fb;
      for (const auto& x : along[0]) fa.push_back(x.second);
      const auto start = std::find_if(along[1].begin(), along[1].end(), [&](const auto& x) { return x.second == fa.front(); });
      if (start == along[1].end()) throw PreconditionError("a boundary loop has features on one mesh only");
      std::rotate(along[1].begin(), start, along[1].end());
      for (const auto& x : along[1]) fb.push_back(x.second);
      if (fa != fb) throw PreconditionError("the features on a boundary loop come in different orders on the two meshes");
      for (std::size_t k = 0; k < fa.size(); ++k) {
        NetworkSide copy[2] = {side[0], side[1]};
        for (int s = 0; s < 2; ++s) {
          const auto& lp = *loop[s];
          const std::size_t from = along[s][k].first, to = along[s][(k + 1) % fa.size()].first;
          std::vector<Halfedge_index> hs;
          std::size_t x = from;
          do {
            const std::size_t y = (x + 1) % lp.size();
            hs.push_back(CGAL::halfedge(lp[x], lp[y], copy[s].r.mesh).first);
            x = y;
          } while (x != to);
          add_network_path(copy[s], static_cast<int>(paths.size()), hs);
        }
        commit_path(fa[k], fa[(k + 1) % fa.size()], std::move(copy[0]), std::move(copy[1]), true);
      }
    }
    for (int s = 0; s < 2; ++s) faces[s] = network_faces(side[s]);
  }

  // The refined face of region `label` farthest (face steps) from the region's boundary.
  Face_index central_face(int s, int label) const {
    const Mesh& m = side[s].r.mesh;
    std::vector<int> depth(m.number_of_faces(), -1);
    std::vector<Face_index> frontier;
    for (Face_index f : m.faces()) {
      if (faces[s].face_label[f.idx()] != label) continue;
      bool touches = false;
      for (Vertex_index v : CGAL::vertices_around_face(m.halfedge(f), m)) touches |= side[s].vertex_network[v.idx()] != 0;
      if (touches) {
        depth[f.idx()] = 0;
        frontier.push_back(f);
      }
    }
    Face_index last = frontier.empty() ? Face_index(0) : frontier.front();
    for (std::size_t k = 0; k < frontier.size(); ++k) {
      const Face_index f = frontier[k];
      last = f;
      for (Halfedge_index h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
        const Face_index g = m.face(m.opposite(h));
        if (g == Face_index() || depth[g.idx()] >= 0 || faces[s].face_label[g.idx()] != label) continue;
        depth[g.idx()] = depth[f.idx()] + 1;
        frontier.push_back(g);
      }
    }
    if (frontier.empty()) {
      for (Face_index f : m.faces()) {
        if (faces[s].face_label[f.idx()] == label) return f;
      }
    }
    return last;
  }

  Vertex_index add_center(int s, Face_index f) {
    RefinedMesh& r = side[s].r;
    const Face_index of(r.face_original[f.idx()]);
    double w[3] = {0, 0, 0};
    for (Vertex_index v : CGAL::vertices_around_face(r.mesh.halfedge(f), r.mesh)) {
      const Point_3 b = *barycentric_in_face(r.place[v.idx()], of, *original[s]);
      const double sum = b.x() + b.y() + b.z();
      w[0] += b.x() / sum / 3;
      w[1] += b.y() / sum / 3;
      w[2] += b.z() / sum / 3;
    }
    const Halfedge_index h = CGAL::Euler::add_center_vertex(r.mesh.halfedge(f), r.mesh);
    const Vertex_index c = r.mesh.target(h);
    const SurfacePoint place = SurfacePoint::in_face(of, w[0], w[1], w[2]);
    r.place.resize(r.mesh.number_of_vertices());
    r.place[c.idx()] = place;
    r.mesh.point(c) = position_3(place, *original[s]);
    r.mesh.set_vertex_halfedge_to_border_halfedge();
    r.face_original.resize(r.mesh.number_of_faces(), of.idx());
    r.face_stamp.resize(r.mesh.number_of_faces(), version + 1);
    for (Face_index g : CGAL::faces_around_target(h, r.mesh)) r.face_stamp[g.idx()] = version + 1;
    grow_network_side(side[s]);
    return c;
  }

  bool insert_feature() {
    const std::size_t limit = options.inserted_limit
                                  ? std::min(options.max_inserted_features, options.inserted_limit->load())
                                  : options.max_inserted_features;
    if (inserted >= limit || !control_edges.empty()) return false;
    int label = -1;
    for (int pass = 0; pass < 2 && label < 0; ++pass) {
      for (std::size_t l = 0; l < faces[0].faces.size(); ++l) {
        const NetworkFace& f = faces[0].faces[l];
        if (pass == 0 ? !f.is_disk() : f.sides() != 3) {
          label = static_cast<int>(l);
          break;
        }
      }
    }
    if (label < 0) return false;
    int label_b = 0;
    const NetworkFace& fa = faces[0].faces[label];
    if (!fa.walks.empty()) {
      const PatchSide side0 = fa.walks[0][0];
      const auto& hs = side[1].path_halfedges[side0.path];
      const Halfedge_index h = side0.reversed ? side[1].r.mesh.opposite(hs.back()) : hs.front();
      label_b = faces[1].face_label[side[1].r.mesh.face(h).idx()];
    }
    const Face_index ca = central_face(0, label), cb = central_face(1, label_b);
    const Vertex_index va = add_center(0, ca), vb = add_center(1, cb);
    add_feature(side[0], va);
    add_feature(side[1], vb);
    parent.push_back(static_cast<int>(parent.size()));
    ++inserted;
    ++version;
    for (int s = 0; s < 2; ++s) faces[s] = network_faces(side[s]);
    say("partition: inserted feature " + std::to_string(parent.size() - 1) + " in network face " + std::to_string(label));
    return true;
  }

  MeshPartition result() const {
    MeshPartition out;
    out.features = parent.size();
    out.paths = paths;
    out.inserted_features = inserted;
    out.counters = counters;
    for (int s = 0; s < 2; ++s) {
      PartitionSide& o = out.side[s];
      o.refined = side[s].r.mesh;
      o.vertex_on_original = side[s].r.place;
      o.face_original = side[s].r.face_original;
      for (Vertex_index v : side[s].feature_vertex) o.feature_vertex.push_back(v.idx());
      for (const auto& hs : side[s].path_halfedges) {
        std::vector<std::uint32_t> vs;
        if (!hs.empty()) vs.push_back(o.refined.source(hs.front()).idx());
        for (Halfedge_index h : hs) vs.push_back(o.refined.target(h).idx());
        o.path_vertices.push_back(vs);
      }
      o.face_patch.assign(o.refined.number_of_faces(), -1);
    }
    // Patches: the network faces of A; B's face of a patch is the one left of its first side.
    for (std::size_t l = 0; l < faces[0].faces.size(); ++l) {
      const NetworkFace& f = faces[0].faces[l];
      PartitionPatch patch;
      if (!f.walks.empty()) patch.sides = f.walks[0];
      for (const PatchSide& ps : patch.sides) patch.corners.push_back(ps.reversed ? paths[ps.path].to : paths[ps.path].from);
      const int id = static_cast<int>(out.patches.size());
      for (std::size_t x = 0; x < faces[0].face_label.size(); ++x) {
        if (faces[0].face_label[x] == static_cast<int>(l)) out.side[0].face_patch[x] = id;
      }
      if (!patch.sides.empty()) {
        const auto& hs = side[1].path_halfedges[patch.sides[0].path];
        const Mesh& mb = side[1].r.mesh;
        const Halfedge_index h = patch.sides[0].reversed ? mb.opposite(hs.back()) : hs.front();
        const int lb = mb.face(h) == Face_index() ? -1 : faces[1].face_label[mb.face(h).idx()];
        for (std::size_t x = 0; x < faces[1].face_label.size(); ++x) {
          if (faces[1].face_label[x] == lb) out.side[1].face_patch[x] = id;
        }
      } else if (faces[1].faces.size() == 1) {
        std::fill(out.side[1].face_patch.begin(), out.side[1].face_patch.end(), id);
      }
      out.patches.push_back(patch);
    }
    return out;
  }

  bool validate_now(MeshPartition& out, bool complete) {
    const auto& check = complete ? options.validate : options.validate_step;
    if (!check) return true;
    ++counters.validations;
    out.counters.validations = counters.validations;
    out.failure = check(out);
    out.verdict = out.failure.empty() ? MeshPartition::Verdict::legal : MeshPartition::Verdict::illegal;
    return out.legal();
  }
};

}  // namespace

MeshPartition partition_consistently(const Mesh& a, const Mesh& b,
                                     const std::vector<std::pair<std::uint32_t, std::uint32_t>>& features,
                                     const PartitionOptions& options) {
  Tracer t;
  t.original[0] = &a;
  t.original[1] = &b;
  t.options = options;
  t.side[0] = make_network_side(a);
  t.side[1] = make_network_side(b);
  t.mean[0] = mean_edge_length(a);
  t.mean[1] = mean_edge_length(b);
  t.scale[0] = std::sqrt(CGAL::to_double(CGAL::Polygon_mesh_processing::area(a)));
  t.scale[1] = std::sqrt(CGAL::to_double(CGAL::Polygon_mesh_processing::area(b)));
  for (const auto& [fa, fb] : features) {
    if (fa >= a.number_of_vertices() || fb >= b.number_of_vertices()) throw PreconditionError("a feature is out of range");
    if (t.side[0].vertex_feature[fa] >= 0 || t.side[1].vertex_feature[fb] >= 0) throw PreconditionError("a feature is repeated");
    add_feature(t.side[0], Vertex_index(fa));
    add_feature(t.side[1], Vertex_index(fb));
    t.parent.push_back(static_cast<int>(t.parent.size()));
  }
  for (const auto& face : options.control_faces) {
    for (std::size_t k = 0; k < face.size(); ++k) {
      const std::uint32_t x = face[k], y = face[(k + 1) % face.size()];
      if (x >= features.size() || y >= features.size() || x == y) throw PreconditionError("the control mesh names a missing feature");
      t.control_edges.insert({static_cast<int>(std::min(x, y)), static_cast<int>(std::max(x, y))});
    }
  }
  for (int s = 0; s < 2; ++s) t.faces[s] = network_faces(t.side[s]);
  t.add_boundary_paths();
  if (t.parent.empty()) t.insert_feature();  // no feature at all: one in the middle of the mesh
  t.say("partition: " + std::to_string(t.parent.size()) + " features, " + std::to_string(t.paths.size()) + " boundary paths");
  bool fresh_since_accept = false;
  std::string failure;
  while (!t.finished()) {
    if (t.queue.empty()) {
      if (fresh_since_accept) {
        if (!t.insert_feature()) {
          failure = "no legal path completes the partition and no feature can be inserted";
          break;
        }
        fresh_since_accept = false;
      }
      t.regenerate();
      fresh_since_accept = true;
      continue;
    }
    Candidate c = t.queue.top();
    t.queue.pop();
    if (t.stale(c)) {
      ++t.counters.retraced_crossing;
      const auto again = t.trace(0, c.i, {c.j}, nullptr, nullptr, true)[0];
      ++t.counters.candidates;
      if (again) t.queue.push({t.key(*again), c.i, c.j, *again, t.version});
      continue;
    }
    if (t.defer_by_b(c)) continue;
    if (t.try_candidate(c)) {
      fresh_since_accept = false;
      if (options.validate_every_step) {
        MeshPartition now = t.result();
        if (!t.validate_now(now, false)) {
          failure = "after path " + std::to_string(t.paths.size() - 1) + ": " + now.failure;
          break;
        }
      }
    }
  }
  MeshPartition out = t.result();
  t.say("partition: " + std::to_string(out.paths.size()) + " paths, " + std::to_string(out.patches.size()) + " patches, " +
        std::to_string(out.inserted_features) + " inserted features");
  if (!failure.empty()) {
    out.verdict = MeshPartition::Verdict::illegal;
    out.failure = failure;
    return out;
  }
  // Without a validator the partition stays uncertified: no flag says legal unchecked.
  if (options.validate) t.validate_now(out, true);
  if (out.verdict != MeshPartition::Verdict::illegal && !options.control_faces.empty()) {
    out.failure = t.compare_with_control(out, options.control_faces);
    if (!out.failure.empty()) out.verdict = MeshPartition::Verdict::illegal;
  }
  return out;
}

}  // namespace ism
