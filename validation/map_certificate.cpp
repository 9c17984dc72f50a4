#include "validation/map_certificate.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>

#include "kernel/mesh_hash.h"
#include "kernel/predicates.h"
#include "kernel/pass_team.h"
#include "kernel/run_jobs.h"

namespace ism {

const char* to_string(MapCheck check) {
  switch (check) {
#define ISM_MAP_CHECK_NAME(name, what) \
  case MapCheck::name:                 \
    return #name;
    ISM_MAP_CHECKS(ISM_MAP_CHECK_NAME)
#undef ISM_MAP_CHECK_NAME
  }
  return "?";
}

const char* describe(MapCheck check) {
  switch (check) {
#define ISM_MAP_CHECK_WHAT(name, what) \
  case MapCheck::name:                 \
    return what;
    ISM_MAP_CHECKS(ISM_MAP_CHECK_WHAT)
#undef ISM_MAP_CHECK_WHAT
  }
  return "?";
}

namespace {

using Vec3 = std::array<double, 3>;
constexpr std::uint32_t none = 0xffffffffu;

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  return a < b ? (std::uint64_t(a) << 32 | b) : (std::uint64_t(b) << 32 | a);
}

// The first failure seen, with its element. Each pass keeps one per part and per
// kind, so the reported witness does not depend on the thread count.
struct Witness {
  bool set = false;
  MapCheck check = MapCheck::meshes;
  long long cell = -1, node = -1, face = -1, v0 = -1, v1 = -1;
  std::string message;
};

Witness fail(MapCheck check, std::string message) {
  Witness w;
  w.set = true;
  w.check = check;
  w.message = std::move(message);
  return w;
}

// What one mesh needs for the checks: its edges (by lower vertex, so that an edge place
// is found in its vertex's short list and sides of faces have an id), boundary flags, and the cells
// grouped by face with a counting sort.
struct MeshTables {
  char name = 'A';
  const std::vector<Point_3>* points = nullptr;
  const std::vector<Triangle>* tris = nullptr;
  std::vector<std::uint32_t> vertex_edges;   // CSR by lower vertex into edge_upper
  std::vector<std::uint32_t> edge_upper;     // per edge: its upper vertex
  std::vector<std::uint8_t> edge_boundary;   // per edge: in one face only
  std::vector<std::uint32_t> face_edge;      // 3 per face: the edge of side k (opposite corner k)
  std::vector<std::uint8_t> vertex_boundary;
  std::vector<std::uint32_t> vertex_node;    // per vertex: its node, `none` if unlocated
  std::vector<std::uint32_t> edge_nodes;     // per edge: nodes placed inside it
  std::vector<std::uint32_t> face_start, face_cells;
  std::vector<std::uint32_t> side_segments;  // 3 per face: boundary segments found
  std::vector<std::uint8_t> face_on;         // faces to tile (all unless local)

  std::uint32_t edge_id(std::uint32_t a, std::uint32_t b) const {
    const std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
    for (std::uint32_t e = vertex_edges[lo]; e < vertex_edges[lo + 1]; ++e)
      if (edge_upper[e] == hi) return e;
    return none;
  }
  std::string face_text(std::size_t f) const { return "face " + std::to_string(f) + " of " + name; }
};

// Edge table and the oriented-manifold test: every edge in one or two faces, and in
// two only when they traverse it in opposite directions. Sides are bucketed by their
// lower vertex (a counting sort: no global sort), then ordered within each bucket.
Witness build_edges(MeshTables& m) {
  const std::vector<Triangle>& tris = *m.tris;
  const std::size_t nv = m.points->size();
  std::vector<std::uint32_t> start(nv + 1, 0);
  for (std::size_t f = 0; f < tris.size(); ++f) {
    const Triangle& t = tris[f];
    for (int k = 0; k < 3; ++k) {
      if (t[k] >= nv) return fail(MapCheck::meshes, m.face_text(f) + " names vertex " + std::to_string(t[k]) + ", out of range");
    }
    for (int k = 0; k < 3; ++k) ++start[std::min(t[(k + 1) % 3], t[(k + 2) % 3]) + 1];
  }
  for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<std::pair<std::uint32_t, std::uint32_t>> sides(3 * tris.size());  // (upper vertex, 3 f + k)
  {
    std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
    for (std::uint32_t f = 0; f < tris.size(); ++f) {
      const Triangle& t = tris[f];
      for (std::uint32_t k = 0; k < 3; ++k) {
        const std::uint32_t a = t[(k + 1) % 3], b = t[(k + 2) % 3];
        sides[next[std::min(a, b)]++] = {std::max(a, b), 3 * f + k};
      }
    }
  }
  m.face_edge.assign(3 * tris.size(), none);
  m.vertex_boundary.assign(nv, 0);
  m.vertex_edges.assign(nv + 1, 0);
  m.edge_upper.clear();
  m.edge_boundary.clear();
  for (std::uint32_t lo = 0; lo < nv; ++lo) {
    m.vertex_edges[lo] = std::uint32_t(m.edge_upper.size());
    std::sort(sides.begin() + start[lo], sides.begin() + start[lo + 1]);
    for (std::size_t i = start[lo]; i < start[lo + 1];) {
      std::size_t j = i + 1;
      while (j < start[lo + 1] && sides[j].first == sides[i].first) ++j;
      const std::uint32_t hi = sides[i].first;
      const auto from = [&](std::size_t s) { return tris[sides[s].second / 3][(sides[s].second % 3 + 1) % 3]; };
      if (j - i > 2 || (j - i == 2 && from(i) == from(i + 1))) {
        Witness w = fail(MapCheck::meshes, std::string("edge {") + std::to_string(lo) + ", " + std::to_string(hi) + "} of " +
                                               m.name + (j - i > 2 ? " is in more than two faces" : " is traversed twice in one direction (not oriented)"));
        w.v0 = lo, w.v1 = hi, w.face = sides[i].second / 3;
        return w;
      }
      const std::uint32_t id = std::uint32_t(m.edge_upper.size());
      m.edge_upper.push_back(hi);
      m.edge_boundary.push_back(j - i == 1);
      if (j - i == 1) m.vertex_boundary[lo] = m.vertex_boundary[hi] = 1;
      for (std::size_t s = i; s < j; ++s) m.face_edge[sides[s].second] = id;
      i = j;
    }
  }
  m.vertex_edges[nv] = std::uint32_t(m.edge_upper.size());
  return {};
}

bool weight_ok(double w) { return std::isfinite(w) && w > 0; }

// The place is well formed on mesh m: ids in range, an edge place names a real edge,
// the weights it uses are finite and positive.
std::string place_problem(const MapPlace& p, const MeshTables& m) {
  const std::size_t nv = m.points->size(), nf = m.tris->size();
  switch (p.kind) {
    case MapPlace::Kind::vertex:
      if (p.ids[0] >= nv) return "vertex " + std::to_string(p.ids[0]) + " out of range";
      return {};
    case MapPlace::Kind::edge:
      if (p.ids[0] >= nv || p.ids[1] >= nv) return "edge vertex out of range";
      if (p.ids[0] == p.ids[1] || m.edge_id(p.ids[0], p.ids[1]) == none)
        return "{" + std::to_string(p.ids[0]) + ", " + std::to_string(p.ids[1]) + "} is not an edge";
      if (!weight_ok(p.weights[0]) || !weight_ok(p.weights[1])) return "edge weight not finite and positive";
      return {};
    case MapPlace::Kind::face:
      if (p.ids[0] >= nf) return "face " + std::to_string(p.ids[0]) + " out of range";
      if (!weight_ok(p.weights[0]) || !weight_ok(p.weights[1]) || !weight_ok(p.weights[2]))
        return "face weight not finite and positive";
      return {};
  }
  return "unknown kind";
}

Orientation det_sign(const Vec3& p, const Vec3& q, const Vec3& r) {
  return orientation_3_origin(Point_3(p[0], p[1], p[2]), Point_3(q[0], q[1], q[2]), Point_3(r[0], r[1], r[2]));
}

// The side (slot k with both zero) a segment between two frame points lies on, or -1.
// Two distinct points of a triangle share at most one zero slot.
int shared_side(const Vec3& p, const Vec3& q) {
  for (int k = 0; k < 3; ++k)
    if (p[k] == 0 && q[k] == 0) return k;
  return -1;
}

// det[p, q, e_k] > 0: the segment p -> q on side k runs from corner k+1 towards k+2.
// Entries are zero or positive weights, so when one product of the 2x2 minor
// p_{k+1} q_{k+2} - p_{k+2} q_{k+1} has a zero factor the sign is read off exactly.
bool forward_on_side(const Vec3& p, const Vec3& q, int k) {
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  if (p[j] == 0 || q[i] == 0) return p[i] > 0 && q[j] > 0;
  Vec3 e{0, 0, 0};
  e[k] = 1;
  return det_sign(p, q, e) == Orientation::positive;
}

// What a cell edge u -> v is in a face's frame, read by the tiling: inside the face, or
// on side k running forward (corner k+1 towards k+2) or backward. Computed once per
// cell edge and mesh in check_cells, from the frames it computes anyway, so that the
// tiling reads no node again.
constexpr std::uint8_t inner_edge = 3;
constexpr std::uint8_t backward_side = 4;  // + k
//
// forward_side_code is side_code for an edge of a cell whose fan is positive in this
// frame, without a predicate: such a cell runs forward along every side it touches. An
// edge a -> b on side s is an edge of a fan triangle (a, b, r) (the fan's first and last
// edges with its first and last triangle), and with a_s = b_s = 0 that triangle's
// determinant expands along column s to r_s det[a, b, e_s]. It is positive and r_s >= 0
// (weights are never negative), so det[a, b, e_s] > 0: forward_on_side, exactly.
std::uint8_t forward_side_code(const Vec3& p, const Vec3& q) {
  const int side = shared_side(p, q);
  return side < 0 ? inner_edge : std::uint8_t(side);
}
std::uint8_t side_code(const Vec3& p, const Vec3& q) {
  const std::uint8_t code = forward_side_code(p, q);
  return code == inner_edge || forward_on_side(p, q, code) ? code : std::uint8_t(backward_side + code);
}

using CellEdges = std::vector<std::pair<std::uint64_t, std::uint32_t>>;

// Every cell edge once per cell as (key, cell * 2 + (u > v)), in std::sort's order:
// the key holds the edge's two nodes, the lower first, and the low bit says which way
// the cell's boundary runs along it (u -> v: the cell is on the left of u -> v), so the
// same list answers "which cell is left of u -> v" without a second, directed sort. A
// counting sort on the key's upper half (a node), filled straight from the cells, then
// each node's short bucket sorted: the global sort of these pairs, and the copies it
// allocated, took two thirds of a partition's check. \pre every cell node is below
// nodes.size().
CellEdges sorted_cell_edges(const InterSurfaceMap& map) {
  const std::size_t nn = map.nodes.size(), nc = map.cell_count();
  const auto each_edge = [&](auto&& visit) {
    for (std::uint32_t c = 0; c < nc; ++c) {
      const std::uint32_t b = map.cell_offsets[c], k = map.cell_offsets[c + 1] - b;
      for (std::uint32_t j = 0; j < k; ++j) {
        const std::uint32_t u = map.cell_nodes[b + j], v = map.cell_nodes[j + 1 == k ? b : b + j + 1];
        visit(edge_key(u, v), c * 2 + (u > v));
      }
    }
  };
  std::vector<std::uint32_t> next(nn + 1, 0);  // bucket starts, then (after filling) bucket ends
  each_edge([&](std::uint64_t key, std::uint32_t) { ++next[(key >> 32) + 1]; });
  for (std::size_t n = 0; n < nn; ++n) next[n + 1] += next[n];
  std::vector<std::pair<std::uint64_t, std::uint32_t>> edges(map.cell_nodes.size());
  each_edge([&](std::uint64_t key, std::uint32_t c) { edges[next[key >> 32]++] = {key, c}; });
  for (std::size_t n = 0; n < nn; ++n) std::sort(edges.begin() + (n == 0 ? 0 : next[n - 1]), edges.begin() + next[n]);
  return edges;
}

// The entries of sorted_cell_edges with edge key `key` (empty when it is no cell edge).
std::pair<CellEdges::const_iterator, CellEdges::const_iterator> edge_group(const CellEdges& edges, std::uint64_t key) {
  auto first = std::lower_bound(edges.begin(), edges.end(), std::make_pair(key, std::uint32_t(0)));
  auto last = first;
  while (last != edges.end() && last->first == key) ++last;
  return {first, last};
}

// A small open-addressing table from 64-bit keys to a 32-bit value and a count, for
// one face's cell edges at a time: sized to the face and emptied slot by slot, so a
// face costs its own size, not the table's. Keys are never ~0 (nodes are below 2^32 - 1).
class FaceTable {
 public:
  struct Entry {
    std::uint32_t value = 0, count = 0;
  };
  void reset(std::size_t n) {
    for (const std::size_t slot : used_) keys_[slot] = empty;
    used_.clear();
    std::size_t capacity = 16;
    while (capacity < 2 * n) capacity *= 2;
    if (keys_.size() < capacity) {
      keys_.assign(capacity, empty);
      entries_.resize(capacity);
    }
    mask_ = capacity - 1;
  }
  // The entry of `key`, made {value, 0} if new.
  Entry& at(std::uint64_t key, std::uint32_t value) {
    std::size_t slot = start(key);
    while (keys_[slot] != empty && keys_[slot] != key) slot = (slot + 1) & mask_;
    if (keys_[slot] == empty) {
      keys_[slot] = key;
      entries_[slot] = {value, 0};
      used_.push_back(slot);
    }
    return entries_[slot];
  }
  const Entry* find(std::uint64_t key) const {
    for (std::size_t slot = start(key); keys_[slot] != empty; slot = (slot + 1) & mask_)
      if (keys_[slot] == key) return &entries_[slot];
    return nullptr;
  }

 private:
  static constexpr std::uint64_t empty = ~std::uint64_t(0);
  std::size_t start(std::uint64_t key) const { return std::size_t((key * 0x9e3779b97f4a7c15ull) >> 40) & mask_; }
  std::vector<std::uint64_t> keys_;
  std::vector<Entry> entries_;
  std::vector<std::size_t> used_;
  std::size_t mask_ = 0;
};

// Whether a face's inner cell edges (key, cell * 2 + way) pair up: every key exactly
// twice, from two different cells running opposite ways. When it says no, the tiling
// sorts them and reports the first unpaired key, the witness it always reported.
bool inner_edges_paired(const std::vector<std::pair<std::uint64_t, std::uint32_t>>& inner, FaceTable& table) {
  table.reset(inner.size());
  std::size_t pairs = 0;
  for (const auto& [key, value] : inner) {
    FaceTable::Entry& e = table.at(key, value);
    if (e.count++ == 0) continue;
    if (e.count != 2 || (e.value & 1) == (value & 1) || e.value / 2 == value / 2) return false;
    ++pairs;
  }
  return 2 * pairs == inner.size();  // no key more than twice, so every key twice
}

// Whether the side segments (side, from, to, cell) chain each side of a face with
// corners `start` -> `stop` once: distinct starts, every side walked from its first
// corner to its last through segments that all get used. Sets steps per side. When
// it says no, the tiling sorts them and reports its witness as before.
bool sides_chained(const std::vector<std::array<std::uint32_t, 4>>& segments, const std::array<std::uint32_t, 3>& start,
                   const std::array<std::uint32_t, 3>& stop, FaceTable& table, std::array<std::uint32_t, 3>& steps) {
  table.reset(segments.size());
  std::array<std::uint32_t, 3> on_side{0, 0, 0};
  for (const auto& g : segments) {
    FaceTable::Entry& e = table.at(std::uint64_t(g[0]) << 32 | g[1], g[2]);
    if (e.count++ != 0) return false;
    ++on_side[g[0]];
  }
  for (std::uint32_t side = 0; side < 3; ++side) {
    // Segments run strictly forward along their side (checked when they were
    // gathered), so the walk ends.
    std::uint32_t at = start[side];
    steps[side] = 0;
    while (at != stop[side]) {
      const FaceTable::Entry* e = table.find(std::uint64_t(side) << 32 | at);
      if (!e) return false;
      at = e->value;
      ++steps[side];
    }
    if (steps[side] != on_side[side]) return false;
  }
  return true;
}

// The first set witness in part order.
Witness first_of(std::vector<Witness>& per_part) {
  for (Witness& w : per_part)
    if (w.set) return std::move(w);
  return {};
}

// What the passes checked. Of a map that does not certify they count the parts that
// were checked before the pass was decided, which may depend on the thread count.
struct Counts {
  std::size_t fan = 0, paired = 0, segments = 0, tiled = 0;
  Counts& operator+=(const Counts& o) {
    fan += o.fan, paired += o.paired, segments += o.segments, tiled += o.tiled;
    return *this;
  }
};

class Certifier {
 public:
  Certifier(const InterSurfaceMap& map, MeshTables& a, MeshTables& b, const MapCertifyOptions& options)
      : map_(map), a_(a), b_(b), threads_(std::max(1, options.threads)), faces_a_(options.faces_a) {}

  Witness run(MapCertificate& out);

 private:
  Witness run_checks(MapCertificate& out);
  Witness check_cell_structure();
  Witness check_places(bool cell_nodes_in_range);
  Witness locate_vertices(MeshTables& m, bool on_a);
  Witness check_nodes_used() const;
  void select_work();
  void group_cells(MeshTables& m, const std::vector<std::uint32_t>& cell_face);
  Witness check_geometry();
  Witness check_cells();
  Witness tile_faces(MeshTables& m, bool on_a);
  Witness check_edges(MeshTables& m);
  Witness check_boundaries();
  Witness check_partition(MapCertificate& out);
  Witness check_triangular_patches(const CellEdges& edges, const std::vector<std::uint8_t>& on_path) const;
  // Independent checks run as the parts of one team pass; their witnesses, in order.
  std::vector<Witness> each(const std::vector<std::function<Witness()>>& checks);

  const MapPlace& place(std::uint32_t node, bool on_a) const { return on_a ? map_.nodes[node].on_a : map_.nodes[node].on_b; }

  const InterSurfaceMap& map_;
  MeshTables &a_, &b_;
  int threads_;
  PassTeam* team_ = nullptr;  // the passes' threads, for the length of run_checks
  // Set when run_checks returns: a partition check still running beside it (its
  // result no longer needed after an earlier failure) stops at its next stage.
  std::atomic<bool> abandoned_{false};
  const std::vector<std::uint32_t>& faces_a_;
  std::vector<std::uint8_t> cell_on_;  // cells to check (all unless local)
  // Per cell node (as cell_nodes): side_code of the edge to the next node in the
  // cell's face of A and of B; set by check_cells for the cells it checks, and
  // complete only when check_cells found no failure (the tiling runs only then, and
  // then no code is backward_side + k).
  std::vector<std::uint8_t> side_code_a_, side_code_b_;
  Counts counts_;                      // summed over the parts of every pass
};

Witness Certifier::check_cell_structure() {
  const std::size_t nc = map_.cell_face_a.size();
  if (map_.cell_face_b.size() != nc || map_.cell_offsets.size() != nc + 1 || map_.cell_offsets[0] != 0 ||
      map_.cell_offsets[nc] != map_.cell_nodes.size())
    return fail(MapCheck::meshes, "the cell arrays have inconsistent sizes");
  // The checks index a cell's edges as cell * 2 + way in 32 bits.
  if (nc >= (std::size_t(1) << 31)) return fail(MapCheck::meshes, "more than 2^31 - 1 cells");
  for (std::size_t c = 0; c < nc; ++c) {
    if (map_.cell_offsets[c + 1] < map_.cell_offsets[c]) return fail(MapCheck::meshes, "cell offsets decrease");
    if (map_.cell_face_a[c] >= a_.tris->size() || map_.cell_face_b[c] >= b_.tris->size()) {
      Witness w = fail(MapCheck::meshes, "cell " + std::to_string(c) + " names a face out of range");
      w.cell = static_cast<long long>(c);
      return w;
    }
  }
  return {};
}

// `cell_nodes_in_range`: every cell names existing nodes (known beforehand), so only
// the nodes' places need reading.
Witness Certifier::check_places(bool cell_nodes_in_range) {
  const std::size_t nn = map_.nodes.size();
  const Parts parts{nn, 4096};
  std::vector<Witness> found(parts.count());
  team_->run(parts, [&](std::size_t begin, std::size_t end, std::size_t part) {
    for (std::size_t n = begin; n < end; ++n) {
      for (bool on_a : {true, false}) {
        const std::string problem = place_problem(place(std::uint32_t(n), on_a), on_a ? a_ : b_);
        if (problem.empty()) continue;
        Witness& w = found[part];
        w = fail(MapCheck::places, "node " + std::to_string(n) + " on " + (on_a ? 'A' : 'B') + ": " + problem);
        w.node = static_cast<long long>(n);
        return true;
      }
    }
    return false;
  });
  if (Witness w = first_of(found); w.set) return w;
  for (std::size_t i = 0; i < map_.cell_nodes.size() && !cell_nodes_in_range; ++i) {
    if (map_.cell_nodes[i] >= nn) {
      const auto c = std::upper_bound(map_.cell_offsets.begin(), map_.cell_offsets.end(), std::uint32_t(i)) -
                     map_.cell_offsets.begin() - 1;
      Witness w = fail(MapCheck::places, "cell " + std::to_string(c) + " names node " + std::to_string(map_.cell_nodes[i]) + ", out of range");
      w.cell = c;
      return w;
    }
  }
  return {};
}

// Every vertex is the place of exactly one node; counts the nodes inside each edge.
Witness Certifier::locate_vertices(MeshTables& m, bool on_a) {
  m.vertex_node.assign(m.points->size(), none);
  m.edge_nodes.assign(m.edge_upper.size(), 0);
  for (std::size_t n = 0; n < map_.nodes.size(); ++n) {
    const MapPlace& p = place(std::uint32_t(n), on_a);
    if (p.kind == MapPlace::Kind::edge) ++m.edge_nodes[m.edge_id(p.ids[0], p.ids[1])];
    if (p.kind != MapPlace::Kind::vertex) continue;
    if (m.vertex_node[p.ids[0]] != none) {
      Witness w = fail(MapCheck::vertex_location, std::string("vertex ") + std::to_string(p.ids[0]) + " of " + m.name +
                                                      " is the place of nodes " + std::to_string(m.vertex_node[p.ids[0]]) +
                                                      " and " + std::to_string(n));
      w.node = static_cast<long long>(n);
      return w;
    }
    m.vertex_node[p.ids[0]] = std::uint32_t(n);
  }
  for (std::size_t v = 0; v < m.vertex_node.size(); ++v) {
    if (m.vertex_node[v] == none) {
      Witness w = fail(MapCheck::vertex_location, std::string("vertex ") + std::to_string(v) + " of " + m.name + " is no node's place");
      w.v0 = static_cast<long long>(v);
      return w;
    }
  }
  return {};
}

// Every node is a corner of some cell.
Witness Certifier::check_nodes_used() const {
  std::vector<std::uint8_t> used(map_.nodes.size(), 0);
  for (std::uint32_t n : map_.cell_nodes) used[n] = 1;
  const auto unused = std::find(used.begin(), used.end(), 0);
  if (unused == used.end()) return {};
  const std::size_t n = std::size_t(unused - used.begin());
  Witness w = fail(MapCheck::vertex_location, "node " + std::to_string(n) + " is in no cell");
  w.node = static_cast<long long>(n);
  return w;
}

// Which cells and faces to check: everything, or (local) the cells of the given faces
// of A, the faces of B they touch and all cells of those faces.
void Certifier::select_work() {
  const std::size_t nc = map_.cell_count();
  a_.face_on.assign(a_.tris->size(), faces_a_.empty());
  b_.face_on.assign(b_.tris->size(), faces_a_.empty());
  cell_on_.assign(nc, faces_a_.empty());
  if (faces_a_.empty()) return;
  for (std::uint32_t f : faces_a_)
    if (f < a_.face_on.size()) a_.face_on[f] = 1;
  for (std::size_t c = 0; c < nc; ++c)
    if (a_.face_on[map_.cell_face_a[c]]) b_.face_on[map_.cell_face_b[c]] = 1;
  for (std::size_t c = 0; c < nc; ++c)
    cell_on_[c] = a_.face_on[map_.cell_face_a[c]] || b_.face_on[map_.cell_face_b[c]];
}

void Certifier::group_cells(MeshTables& m, const std::vector<std::uint32_t>& cell_face) {
  const std::size_t nf = m.tris->size();
  m.face_start.assign(nf + 1, 0);
  for (std::uint32_t f : cell_face) ++m.face_start[f + 1];
  for (std::size_t f = 0; f < nf; ++f) m.face_start[f + 1] += m.face_start[f];
  m.face_cells.resize(cell_face.size());
  std::vector<std::uint32_t> next(m.face_start.begin(), m.face_start.end() - 1);
  for (std::size_t c = 0; c < cell_face.size(); ++c) m.face_cells[next[cell_face[c]]++] = std::uint32_t(c);
}

// Per cell: every node expressible in the cell's faces (vertex_location), then every
// fan triangle positive in both frames (cell_orientation, or edge_crossings when the
// cell is positive in one frame and runs backwards along a mesh edge in the other).
Witness Certifier::check_cells() {
  const std::size_t nc = map_.cell_count();
  side_code_a_.assign(map_.cell_nodes.size(), inner_edge);
  side_code_b_.assign(map_.cell_nodes.size(), inner_edge);
  const Parts parts{nc, 2048};
  std::vector<Witness> located(parts.count()), hard(parts.count()), backward(parts.count()), one_sided(parts.count());
  std::vector<Counts> part_counts(parts.count());
  team_->run(parts, [&](std::size_t begin, std::size_t end, std::size_t part) {
    std::vector<Vec3> pa, pb;
    Counts counts;  // local: the parts' counters are written once, at the end
    for (std::size_t c = begin; c < end && !located[part].set; ++c) {
      if (!cell_on_[c]) continue;
      const std::uint32_t *first = map_.cell_nodes.data() + map_.cell_offsets[c],
                          *last = map_.cell_nodes.data() + map_.cell_offsets[c + 1];
      const std::size_t k = std::size_t(last - first);
      const std::uint32_t fa = map_.cell_face_a[c], fb = map_.cell_face_b[c];
      pa.resize(k);
      pb.resize(k);
      for (std::size_t i = 0; i < k; ++i) {
        const MapNode& node = map_.nodes[first[i]];
        const bool in_a = weights_in_face(node.on_a, (*a_.tris)[fa], fa, pa[i]);
        if (!in_a || !weights_in_face(node.on_b, (*b_.tris)[fb], fb, pb[i])) {
          Witness& w = located[part];
          w = fail(MapCheck::vertex_location, "node " + std::to_string(first[i]) + " of cell " + std::to_string(c) +
                                                  " is not placed on the cell's " + (in_a ? b_.face_text(fb) : a_.face_text(fa)));
          w.cell = static_cast<long long>(c), w.node = first[i], w.face = in_a ? fb : fa;
          break;
        }
      }
      if (located[part].set || hard[part].set) continue;
      const std::uint32_t offset = map_.cell_offsets[c];
      if (k < 3) {
        hard[part] = fail(MapCheck::cell_orientation, "cell " + std::to_string(c) + " has " + std::to_string(k) + " nodes");
        hard[part].cell = static_cast<long long>(c);
        continue;
      }
      // Signs of the fan in each frame: zeros, negatives.
      int zero[2] = {0, 0}, negative[2] = {0, 0};
      for (std::size_t i = 1; i + 1 < k; ++i) {
        for (int s = 0; s < 2; ++s) {
          const std::vector<Vec3>& p = s == 0 ? pa : pb;
          const Orientation o = det_sign(p[0], p[i], p[i + 1]);
          zero[s] += o == Orientation::zero;
          negative[s] += o == Orientation::negative;
        }
      }
      counts.fan += k - 2;
      const bool bad_a = zero[0] + negative[0] > 0, bad_b = zero[1] + negative[1] > 0;
      for (std::size_t i = 0; i < k; ++i) {
        const std::size_t j = i + 1 == k ? 0 : i + 1;
        side_code_a_[offset + i] = bad_a ? side_code(pa[i], pa[j]) : forward_side_code(pa[i], pa[j]);
        side_code_b_[offset + i] = bad_b ? side_code(pb[i], pb[j]) : forward_side_code(pb[i], pb[j]);
      }
      if (!bad_a && !bad_b) continue;
      const int s = bad_a ? 0 : 1;
      const MeshTables& m = s == 0 ? a_ : b_;
      const std::uint32_t f = s == 0 ? fa : fb;
      if (zero[0] + zero[1] > 0 || (bad_a && bad_b)) {
        const bool degenerate = zero[0] + zero[1] > 0;
        const int in = zero[0] > 0 || (!degenerate && bad_a) ? 0 : 1;
        const MeshTables& mi = in == 0 ? a_ : b_;
        hard[part] = fail(MapCheck::cell_orientation, "cell " + std::to_string(c) + " is " +
                                                            (degenerate ? "degenerate" : "clockwise") + " in " +
                                                            mi.face_text(in == 0 ? fa : fb));
        hard[part].cell = static_cast<long long>(c), hard[part].face = in == 0 ? fa : fb;
        continue;
      }
      const std::uint8_t* code = (s == 0 ? side_code_a_ : side_code_b_).data() + offset;
      bool found = false;
      for (std::size_t i = 0; i < k && !found && !backward[part].set; ++i) {
        if (code[i] < backward_side) continue;
        const int side = code[i] - backward_side;
        const Triangle& t = (*m.tris)[f];
        Witness& w = backward[part];
        w = fail(MapCheck::edge_crossings, "cell " + std::to_string(c) + " runs backwards along edge {" +
                                               std::to_string(t[(side + 1) % 3]) + ", " + std::to_string(t[(side + 2) % 3]) +
                                               "} of " + m.name + ": the meshes disagree on the order of its crossings");
        w.cell = static_cast<long long>(c), w.face = f, w.node = first[i];
        w.v0 = t[(side + 1) % 3], w.v1 = t[(side + 2) % 3];
        found = true;
      }
      if (!found && !one_sided[part].set) {
        one_sided[part] = fail(MapCheck::cell_orientation, "cell " + std::to_string(c) + " is not counterclockwise in " + m.face_text(f));
        one_sided[part].cell = static_cast<long long>(c), one_sided[part].face = f;
      }
    }
    part_counts[part] += counts;
    return located[part].set;  // the kind that comes first: later parts cannot matter
  });
  for (const Counts& c : part_counts) counts_ += c;
  for (std::vector<Witness>* kind : {&located, &hard, &backward, &one_sided}) {
    Witness w = first_of(*kind);
    if (w.set) return w;
  }
  return {};
}

// The cells of every face of m tile it: reversed pairs for edges off the sides, a
// forward corner-to-corner chain on each side.
Witness Certifier::tile_faces(MeshTables& m, bool on_a) {
  const std::size_t nf = m.tris->size();
  m.side_segments.assign(3 * nf, 0);
  // Parts of about 2048 cells (a face of a tile map holds tens of cells, of an
  // identity map one).
  const std::size_t cells = m.face_cells.size();
  const Parts parts{nf, std::max<std::size_t>(16, nf * 2048 / std::max<std::size_t>(1, cells))};
  std::vector<Witness> found(parts.count());
  std::vector<Counts> part_counts(parts.count());
  team_->run(parts, [&](std::size_t begin, std::size_t end, std::size_t part) {
    std::vector<std::pair<std::uint64_t, std::uint32_t>> inner;  // edge key, cell * 2 + (from > to)
    std::vector<std::array<std::uint32_t, 4>> segments;           // side, from, to, cell
    FaceTable table;
    const std::vector<std::uint8_t>& side_codes = on_a ? side_code_a_ : side_code_b_;
    Counts counts;  // local: the parts' counters are written once, at the end
    Witness& w = found[part];
    for (std::size_t f = begin; f < end && !w.set; ++f) {
      if (!m.face_on[f]) continue;
      const Triangle& t = (*m.tris)[f];
      if (m.face_start[f] == m.face_start[f + 1]) {
        w = fail(MapCheck::face_tiling, m.face_text(f) + " has no cell");
        w.face = static_cast<long long>(f);
        break;
      }
      inner.clear();
      segments.clear();
      for (std::uint32_t i = m.face_start[f]; i < m.face_start[f + 1]; ++i) {
        const std::uint32_t c = m.face_cells[i];
        const std::uint32_t *first = map_.cell_nodes.data() + map_.cell_offsets[c],
                            *last = map_.cell_nodes.data() + map_.cell_offsets[c + 1];
        const std::size_t k = std::size_t(last - first);
        const std::uint8_t* code = side_codes.data() + map_.cell_offsets[c];
        for (std::size_t j = 0; j < k; ++j) {
          const std::uint32_t u = first[j], v = first[(j + 1) % k];
          if (code[j] == inner_edge) {
            inner.emplace_back(edge_key(u, v), c * 2 + (u > v));
            continue;
          }
          // Forward: the tiling runs only on cells whose fans are positive (forward_side_code).
          segments.push_back({std::uint32_t(code[j]), u, v, c});
        }
      }
      // Inner edges: paired through the table; sorted and walked only when it finds a
      // fault, for the witness in key order.
      if (inner_edges_paired(inner, table)) {
        counts.paired += inner.size() / 2;
        inner.clear();
      }
      std::sort(inner.begin(), inner.end());
      for (std::size_t i = 0; i < inner.size() && !w.set;) {
        std::size_t j = i + 1;
        while (j < inner.size() && inner[j].first == inner[i].first) ++j;
        const bool paired = j - i == 2 && (inner[i].second & 1) != (inner[i + 1].second & 1) &&
                            inner[i].second / 2 != inner[i + 1].second / 2;
        if (!paired) {
          const std::uint32_t u = std::uint32_t(inner[i].first >> 32), v = std::uint32_t(inner[i].first);
          const bool twice = j - i >= 2 && (inner[i].second & 1) == (inner[i + 1].second & 1);
          w = fail(MapCheck::face_tiling, "in " + m.face_text(f) + ", cell edge {" + std::to_string(u) + ", " + std::to_string(v) +
                                              "} " + (j - i == 1 ? "has no neighbouring cell (a gap)" : twice ? "is used twice in one direction (overlapping cells)" : "is shared by more than two cells"));
          w.cell = inner[i].second / 2, w.face = static_cast<long long>(f), w.node = u;
          break;
        }
        ++counts.paired;
        i = j;
      }
      if (w.set) break;
      // Sides: unique starts, each walked from corner k+1 to corner k+2.
      std::array<std::uint32_t, 3> start, stop, steps;
      for (std::uint32_t side = 0; side < 3; ++side)
        start[side] = m.vertex_node[t[(side + 1) % 3]], stop[side] = m.vertex_node[t[(side + 2) % 3]];
      if (sides_chained(segments, start, stop, table, steps)) {
        for (std::uint32_t side = 0; side < 3; ++side) {
          m.side_segments[3 * f + side] = steps[side];
          counts.segments += steps[side];
        }
        ++counts.tiled;
        continue;
      }
      // The witness, in the order the sorted segments give it.
      std::sort(segments.begin(), segments.end());
      for (std::size_t i = 1; i < segments.size() && !w.set; ++i) {
        if (segments[i][0] == segments[i - 1][0] && segments[i][1] == segments[i - 1][1]) {
          w = fail(MapCheck::face_tiling, "in " + m.face_text(f) + ", two cells leave node " + std::to_string(segments[i][1]) + " along one side (overlap)");
          w.cell = segments[i][3], w.face = static_cast<long long>(f), w.node = segments[i][1];
        }
      }
      for (std::uint32_t side = 0; side < 3 && !w.set; ++side) {
        const std::uint32_t start = m.vertex_node[t[(side + 1) % 3]], stop = m.vertex_node[t[(side + 2) % 3]];
        const auto lo = std::lower_bound(segments.begin(), segments.end(), std::array<std::uint32_t, 4>{side, 0, 0, 0});
        const auto hi = std::lower_bound(segments.begin(), segments.end(), std::array<std::uint32_t, 4>{side + 1, 0, 0, 0});
        std::uint32_t at = start, steps = 0;
        while (at != stop && !w.set) {
          const auto it = std::lower_bound(lo, hi, std::array<std::uint32_t, 4>{side, at, 0, 0});
          if (it == hi || (*it)[1] != at) {
            w = fail(MapCheck::face_tiling, "in " + m.face_text(f) + ", the side from vertex " + std::to_string(t[(side + 1) % 3]) +
                                                " to " + std::to_string(t[(side + 2) % 3]) + " is not covered after node " + std::to_string(at) + " (a gap)");
            w.face = static_cast<long long>(f), w.node = at, w.v0 = t[(side + 1) % 3], w.v1 = t[(side + 2) % 3];
            break;
          }
          at = (*it)[2];
          ++steps;
        }
        if (w.set) break;
        if (steps != std::uint32_t(hi - lo)) {
          w = fail(MapCheck::face_tiling, "in " + m.face_text(f) + ", the side from vertex " + std::to_string(t[(side + 1) % 3]) +
                                              " to " + std::to_string(t[(side + 2) % 3]) + " is covered more than once");
          w.face = static_cast<long long>(f), w.v0 = t[(side + 1) % 3], w.v1 = t[(side + 2) % 3];
          break;
        }
        m.side_segments[3 * f + side] = steps;
        counts.segments += steps;
      }
      if (!w.set) ++counts.tiled;
    }
    part_counts[part] += counts;
    return w.set;
  });
  for (const Counts& c : part_counts) counts_ += c;
  return first_of(found);
}

// Each side's chain holds every node placed inside its edge: both faces of an edge
// list the same crossings, each sorted along the edge, so in reverse order.
Witness Certifier::check_edges(MeshTables& m) {
  for (std::size_t f = 0; f < m.tris->size(); ++f) {
    if (!m.face_on[f]) continue;
    const Triangle& t = (*m.tris)[f];
    for (int side = 0; side < 3; ++side) {
      const std::uint32_t e = m.face_edge[3 * f + side];
      if (m.side_segments[3 * f + side] == m.edge_nodes[e] + 1) continue;
      const std::uint32_t v0 = t[(side + 1) % 3], v1 = t[(side + 2) % 3];
      Witness w = fail(MapCheck::edge_crossings, "edge {" + std::to_string(v0) + ", " + std::to_string(v1) + "} of " + m.name +
                                                     " carries " + std::to_string(m.edge_nodes[e]) + " nodes but " + m.face_text(f) +
                                                     "'s cells cross it at " + std::to_string(m.side_segments[3 * f + side] - 1));
      w.face = static_cast<long long>(f), w.v0 = v0, w.v1 = v1;
      return w;
    }
  }
  return {};
}

bool on_boundary(const MapPlace& p, const MeshTables& m) {
  if (p.kind == MapPlace::Kind::vertex) return m.vertex_boundary[p.ids[0]];
  if (p.kind == MapPlace::Kind::edge) return m.edge_boundary[m.edge_id(p.ids[0], p.ids[1])];
  return false;
}

// Nodes on the boundary of A are on the boundary of B and vice versa.
Witness Certifier::check_boundaries() {
  for (std::size_t n = 0; n < map_.nodes.size(); ++n) {
    const bool ba = on_boundary(map_.nodes[n].on_a, a_), bb = on_boundary(map_.nodes[n].on_b, b_);
    if (ba == bb) continue;
    Witness w = fail(MapCheck::edge_crossings, "node " + std::to_string(n) + " is on the boundary of " + (ba ? "A" : "B") +
                                                   " but not of " + (ba ? "B" : "A"));
    w.node = static_cast<long long>(n);
    return w;
  }
  return {};
}

Witness Certifier::run(MapCertificate& out) {
  counts_ = Counts{};
  Witness w = run_checks(out);
  out.fan_triangles += counts_.fan;
  out.interior_edges_paired += counts_.paired;
  out.boundary_segments += counts_.segments;
  out.faces_tiled += counts_.tiled;
  return w;
}

std::vector<Witness> Certifier::each(const std::vector<std::function<Witness()>>& checks) {
  std::vector<Witness> found(checks.size());
  team_->run(Parts{checks.size(), 1}, [&](std::size_t, std::size_t, std::size_t part) {
    found[part] = checks[part]();
    return false;
  });
  return found;
}

// Cells, face tilings, edges and boundaries, in this order (the first failure).
Witness Certifier::check_geometry() {
  select_work();
  if (Witness w = check_cells(); w.set) return w;
  each({[&] {
          group_cells(a_, map_.cell_face_a);
          return Witness{};
        },
        [&] {
          group_cells(b_, map_.cell_face_b);
          return Witness{};
        }});
  if (Witness w = tile_faces(a_, true); w.set) return w;
  if (Witness w = tile_faces(b_, false); w.set) return w;
  std::vector<Witness> found = each({[&] { return check_edges(a_); }, [&] { return check_edges(b_); }, [&] { return check_boundaries(); }});
  return first_of(found);
}

Witness Certifier::run_checks(MapCertificate& out) {
  if (Witness w = check_cell_structure(); w.set) return w;
  // The partition's checks read only the cells' node lists and the partition (whose
  // indices they check themselves), so once the cells' nodes are known to be in range
  // they run beside every other check, as the team's side job: its helper joins the
  // geometric passes when it is done (on one thread they run after them). The verdict
  // is still the sequential one: a failure of the other checks comes first, and the
  // partition's counts are kept only after them.
  Witness partition;
  MapCertificate partition_counts;
  const std::size_t nn = map_.nodes.size();
  const bool in_range =
      std::all_of(map_.cell_nodes.begin(), map_.cell_nodes.end(), [nn](std::uint32_t n) { return n < nn; });
  const bool side = map_.has_partition && in_range;
  PassTeam team(threads_, map_.cell_count(), side ? std::function<void()>([&] { partition = check_partition(partition_counts); })
                                                  : std::function<void()>());
  team_ = &team;
  struct Leave {  // destroyed before the team, which then waits for its helpers
    Certifier& certifier;
    ~Leave() {
      certifier.abandoned_ = true;
      certifier.team_ = nullptr;
    }
  } leave{*this};
  if (Witness w = check_places(in_range); w.set) return w;
  {
    // Each mesh's vertices located, and every node used by a cell; in this order.
    std::vector<Witness> found =
        each({[&] { return locate_vertices(a_, true); }, [&] { return locate_vertices(b_, false); },
              [&] { return check_nodes_used(); }});
    if (found[0].set) return std::move(found[0]);
    if (found[1].set) return std::move(found[1]);
    out.vertices_located = a_.points->size() + b_.points->size();
    if (found[2].set) return std::move(found[2]);
  }
  if (Witness w = check_geometry(); w.set) return w;
  team.finish();
  if (partition.set) return partition;
  out.paths = partition_counts.paths, out.patches = partition_counts.patches;
  if (!map_.has_partition) {
    // A map built from features carries its partition (docs/map-format.md), unless its
    // vertices were then moved across the paths (ism's relaxation, which drops it).
    const nlohmann::json options = nlohmann::json::parse(map_.options_json, nullptr, false);
    const bool relaxed = options.is_object() && options.contains("relaxation_passes") &&
                         options["relaxation_passes"].is_number_integer() &&
                         options["relaxation_passes"].get<long long>() > 0;
    if (!relaxed && options.is_object() && options.contains("features") && options["features"].is_number_integer() &&
        options["features"].get<long long>() > 0)
      return fail(MapCheck::partition, "the map was built from " + std::to_string(options["features"].get<long long>()) +
                                           " features but stores no partition");
  }
  return {};
}

// The patch layout ISM and the tile maps are built on (Schreiner et al. 2004, slide
// 12): every feature is an end of a path, the mesh boundary runs along paths, the two
// sides of a path lie in different patches, and every patch (a disk, checked before)
// is bounded by exactly three path sides. `edges` are sorted_cell_edges(map_),
// `on_path` marks those of its entries that lie on a path.
Witness Certifier::check_triangular_patches(const CellEdges& edges, const std::vector<std::uint8_t>& on_path) const {
  const MapPartition& part = map_.partition;
  const auto bad = [](std::string message) { return fail(MapCheck::partition, std::move(message)); };
  std::vector<std::uint8_t> is_end(part.feature_nodes.size(), 0);
  for (const MapPartition::Path& path : part.paths) is_end[path.from] = is_end[path.to] = 1;
  for (std::size_t k = 0; k < is_end.size(); ++k)
    if (!is_end[k]) {
      Witness w = bad("feature " + std::to_string(k) + " (node " + std::to_string(part.feature_nodes[k]) +
                      ") is the end of no path");
      w.node = part.feature_nodes[k];
      return w;
    }
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const bool alone = (i == 0 || edges[i - 1].first != edges[i].first) &&
                       (i + 1 == edges.size() || edges[i + 1].first != edges[i].first);
    if (alone && !on_path[i]) {
      Witness w = bad("cell " + std::to_string(edges[i].second / 2) + " has an edge on the mesh boundary {" +
                      std::to_string(edges[i].first >> 32) + ", " + std::to_string(edges[i].first & 0xffffffffu) +
                      "} that lies on no path");
      w.cell = edges[i].second / 2;
      return w;
    }
  }
  // The cell on the left of u -> v: the first of the edge's cells that runs u -> v.
  const auto left_of = [&](std::uint32_t u, std::uint32_t v) {
    const std::uint32_t way = u > v;
    const auto [first, last] = edge_group(edges, edge_key(u, v));
    for (auto it = first; it != last; ++it)
      if ((it->second & 1) == way) return it->second / 2;
    return none;
  };
  std::vector<std::size_t> sides(part.patches, 0);
  for (std::size_t p = 0; p < part.paths.size(); ++p) {
    const std::vector<std::uint32_t>& nodes = part.paths[p].nodes;
    std::array<std::uint32_t, 2> patch{none, none};  // left, right
    for (std::size_t i = 0; i + 1 < nodes.size(); ++i)
      for (int s = 0; s < 2; ++s) {
        const std::uint32_t c = s == 0 ? left_of(nodes[i], nodes[i + 1]) : left_of(nodes[i + 1], nodes[i]);
        if (c == none) continue;
        const std::uint32_t q = part.cell_patch[c];
        if (patch[s] == none) patch[s] = q;
        if (patch[s] != q) return bad("path " + std::to_string(p) + " has more than one patch on one side");
      }
    if (patch[0] != none && patch[0] == patch[1])
      return bad("path " + std::to_string(p) + " has patch " + std::to_string(patch[0]) + " on both sides");
    for (const std::uint32_t q : patch)
      if (q != none) ++sides[q];
  }
  for (std::size_t q = 0; q < part.patches; ++q)
    if (sides[q] != 3)
      return bad("patch " + std::to_string(q) + " is bounded by " + std::to_string(sides[q]) +
                 " path sides, a triangular patch by 3");
  return {};
}

// The partition's legality: paths are simple chains of cell edges between their
// features' nodes, meeting only at features; every patch is connected across
// non-path cell edges, bounded only by paths and the mesh boundary, and has Euler
// characteristic V - E + F = 1 (an oriented connected surface with boundary: a disk).
Witness Certifier::check_partition(MapCertificate& out) {
  const MapPartition& part = map_.partition;
  const std::size_t nn = map_.nodes.size(), nc = map_.cell_count();
  const auto bad = [](std::string message) { return fail(MapCheck::partition, std::move(message)); };
  for (std::uint32_t n : part.feature_nodes)
    if (n >= nn) return bad("a feature names node " + std::to_string(n) + ", out of range");
  if (part.cell_patch.size() != nc) return bad("the patch list does not name every cell");
  // Every cell edge once per cell: (key, cell * 2 + way), sorted.
  const CellEdges edges = sorted_cell_edges(map_);
  if (abandoned_) return {};
  const auto is_cell_edge = [&](std::uint32_t u, std::uint32_t v) {
    const auto [first, last] = edge_group(edges, edge_key(u, v));
    return first != last;
  };
  std::vector<std::uint8_t> feature(nn, 0);
  for (std::uint32_t n : part.feature_nodes) feature[n] = 1;
  std::vector<std::uint32_t> owner(nn, none);  // path through an inner node
  std::vector<std::uint64_t> path_edges;
  for (std::size_t p = 0; p < part.paths.size(); ++p) {
    const MapPartition::Path& path = part.paths[p];
    const std::string name = "path " + std::to_string(p);
    if (path.from >= part.feature_nodes.size() || path.to >= part.feature_nodes.size() || path.nodes.size() < 2)
      return bad(name + " names a feature out of range or has fewer than two nodes");
    if (path.nodes.front() != part.feature_nodes[path.from] || path.nodes.back() != part.feature_nodes[path.to])
      return bad(name + " does not run between its features' nodes");
    for (std::size_t i = 0; i < path.nodes.size(); ++i) {
      const std::uint32_t n = path.nodes[i];
      if (n >= nn) return bad(name + " names node " + std::to_string(n) + ", out of range");
      if (i + 1 < path.nodes.size()) {
        if (!is_cell_edge(n, path.nodes[i + 1]))
          return bad(name + ": nodes " + std::to_string(n) + " and " + std::to_string(path.nodes[i + 1]) + " are not joined by a cell edge");
        path_edges.push_back(edge_key(n, path.nodes[i + 1]));
      }
      if (i == 0 || i + 1 == path.nodes.size()) continue;
      if (feature[n] || owner[n] != none) {
        Witness w = bad(name + " passes node " + std::to_string(n) + ", which is a feature or on " +
                        (owner[n] == p ? "this path already (not simple)" : "another path"));
        w.node = n;
        return w;
      }
      owner[n] = std::uint32_t(p);
    }
  }
  std::sort(path_edges.begin(), path_edges.end());
  for (std::size_t i = 1; i < path_edges.size(); ++i)
    if (path_edges[i] == path_edges[i - 1]) return bad("two paths share a cell edge");
  if (abandoned_) return {};
  // Patches: union cells across non-path edges; those must not change patch.
  std::vector<std::uint32_t> root(nc);
  for (std::size_t c = 0; c < nc; ++c) root[c] = std::uint32_t(c);
  const auto find = [&root](std::uint32_t c) {
    while (root[c] != c) c = root[c] = root[root[c]];
    return c;
  };
  for (std::uint32_t q : part.cell_patch)
    if (q >= part.patches) return bad("a cell names patch " + std::to_string(q) + ", out of range");
  // Which entries of `edges` lie on a path: each path edge looked up once, instead of
  // every shared cell edge looked up among the path edges.
  std::vector<std::uint8_t> on_path(edges.size(), 0);
  for (const std::uint64_t key : path_edges) {
    const auto [first, last] = edge_group(edges, key);
    std::fill(on_path.begin() + (first - edges.begin()), on_path.begin() + (last - edges.begin()), 1);
  }
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    if (edges[i].first != edges[i + 1].first) continue;
    if (on_path[i]) continue;
    const std::uint32_t c0 = edges[i].second / 2, c1 = edges[i + 1].second / 2;
    if (part.cell_patch[c0] != part.cell_patch[c1]) {
      Witness w = bad("cells " + std::to_string(c0) + " and " + std::to_string(c1) + " are in different patches across an edge on no path");
      w.cell = c0;
      return w;
    }
    // The higher root under the lower: with find's halving the trees stay shallow here,
    // where linking either way made finding roots a third of the partition's check.
    const std::uint32_t r0 = find(c0), r1 = find(c1);
    if (r0 < r1) root[r1] = r0;
    else root[r0] = r1;
  }
  if (abandoned_) return {};
  std::vector<std::uint32_t> patch_root(part.patches, none);
  std::vector<long long> euler(part.patches, 0);
  for (std::size_t c = 0; c < nc; ++c) {
    const std::uint32_t q = part.cell_patch[c], r = find(std::uint32_t(c));
    if (patch_root[q] == none) patch_root[q] = r;
    if (patch_root[q] != r) return bad("patch " + std::to_string(q) + " is not connected");
    ++euler[q];
  }
  // Edges: from the sorted cell-edge list, an edge shared by two cells of one patch
  // counts once for it, an edge between two patches (or on the mesh boundary) once for
  // each side's patch.
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j].first == edges[i].first) ++j;
    const std::uint32_t q0 = part.cell_patch[edges[i].second / 2];
    euler[q0] -= 1;
    for (std::size_t k = i + 1; k < j; ++k)
      if (part.cell_patch[edges[k].second / 2] != q0) euler[part.cell_patch[edges[k].second / 2]] -= 1;
    i = j;
  }
  // Nodes: once for every distinct patch among the cells at the node. A node touches
  // few patches (one inside a patch, two on a path, more at a feature), so the first
  // two are kept per node and any further ones listed and deduplicated at the end: one
  // pass over the cells' corners, without the node -> cells table (2 MB on bob / donut)
  // this step built before.
  {
    std::vector<std::array<std::uint32_t, 2>> seen(nn, {none, none});
    std::vector<std::pair<std::uint32_t, std::uint32_t>> more;  // (node, patch)
    for (std::size_t c = 0; c < nc; ++c) {
      const std::uint32_t q = part.cell_patch[c];
      for (std::uint32_t k = map_.cell_offsets[c]; k < map_.cell_offsets[c + 1]; ++k) {
        std::array<std::uint32_t, 2>& at = seen[map_.cell_nodes[k]];
        if (at[0] == q || at[1] == q) continue;
        if (at[0] == none) at[0] = q, euler[q] += 1;
        else if (at[1] == none) at[1] = q, euler[q] += 1;
        else more.emplace_back(map_.cell_nodes[k], q);
      }
    }
    std::sort(more.begin(), more.end());
    more.erase(std::unique(more.begin(), more.end()), more.end());
    for (const auto& [n, q] : more) euler[q] += 1;
  }
  for (std::size_t q = 0; q < part.patches; ++q) {
    if (patch_root[q] == none) return bad("patch " + std::to_string(q) + " has no cell");
    if (euler[q] != 1) return bad("patch " + std::to_string(q) + " has Euler characteristic " + std::to_string(euler[q]) + ", a disk has 1");
  }
  if (Witness w = check_triangular_patches(edges, on_path); w.set) return w;
  out.paths = part.paths.size();
  out.patches = part.patches;
  return {};
}

// Each given feature pair is its feature's node: a vertex place on both meshes, those
// vertices. The places are the stored integers, so this is exact.
Witness check_features(const InterSurfaceMap& map, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs,
                       MapCertificate& out) {
  if (pairs.empty()) return {};
  auto is_vertex = [](const MapPlace& p, std::uint32_t v) { return p.kind == MapPlace::Kind::vertex && p.ids[0] == v; };
  if (!map.has_partition) {
    // No feature nodes stored (a relaxed ism map): each pair's vertex of A must be a
    // node whose place on B is the pair's vertex of B.
    std::vector<std::uint32_t> node_of_a(map.mesh_a.points.size(), std::numeric_limits<std::uint32_t>::max());
    for (std::uint32_t n = 0; n < map.nodes.size(); ++n)
      if (map.nodes[n].on_a.kind == MapPlace::Kind::vertex && map.nodes[n].on_a.ids[0] < node_of_a.size())
        node_of_a[map.nodes[n].on_a.ids[0]] = n;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const std::uint32_t n = pairs[k].first < node_of_a.size() ? node_of_a[pairs[k].first]
                                                                : std::numeric_limits<std::uint32_t>::max();
      if (n == std::numeric_limits<std::uint32_t>::max() || !is_vertex(map.nodes[n].on_b, pairs[k].second)) {
        Witness w = fail(MapCheck::features, "feature " + std::to_string(k) + ": vertex " +
                                                 std::to_string(pairs[k].first) + " of A is not mapped to vertex " +
                                                 std::to_string(pairs[k].second) + " of B");
        if (n != std::numeric_limits<std::uint32_t>::max()) w.node = n;
        return w;
      }
    }
    out.features = pairs.size();
    return {};
  }
  const std::vector<std::uint32_t>& nodes = map.partition.feature_nodes;
  if (nodes.size() < pairs.size())
    return fail(MapCheck::features, std::to_string(pairs.size()) + " feature pairs given, the map has " +
                                        std::to_string(nodes.size()) + " features");
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const MapNode& node = map.nodes[nodes[k]];
    if (!is_vertex(node.on_a, pairs[k].first) || !is_vertex(node.on_b, pairs[k].second)) {
      Witness w = fail(MapCheck::features, "feature " + std::to_string(k) + " (vertex " + std::to_string(pairs[k].first) +
                                               " of A, vertex " + std::to_string(pairs[k].second) + " of B) has node " +
                                               std::to_string(nodes[k]) + ", which is not both");
      w.node = nodes[k];
      return w;
    }
  }
  out.features = pairs.size();
  return {};
}

}  // namespace

MapCertificate certify_map(const InterSurfaceMap& map, const std::vector<Point_3>& points_a,
                           const std::vector<Triangle>& tris_a, const std::vector<Point_3>& points_b,
                           const std::vector<Triangle>& tris_b, const MapCertifyOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  MapCertificate out;
  out.nodes = map.nodes.size();
  out.cells = map.cell_count();
  MeshTables a, b;
  a.name = 'A', a.points = &points_a, a.tris = &tris_a;
  b.name = 'B', b.points = &points_b, b.tris = &tris_b;
  // Each mesh's hash and edge table at once; the verdict is the sequential one (the
  // hashes first, then A's edges, then B's).
  Witness edges_a, edges_b;
  // Four jobs, so that two threads stay busy when one mesh is much larger.
  run_jobs(4, tris_a.size() + tris_b.size() >= 8192 ? options.threads : 1, [&](std::size_t job) {
    switch (job) {
      case 0: edges_a = build_edges(a); break;
      case 1: edges_b = build_edges(b); break;
      case 2: out.hash_a = mesh_hash(points_a, tris_a); break;
      default: out.hash_b = mesh_hash(points_b, tris_b); break;
    }
  });
  Witness w;
  if (out.hash_a != map.mesh_a.hash || out.hash_b != map.mesh_b.hash) {
    w = fail(MapCheck::meshes, std::string("mesh ") + (out.hash_a != map.mesh_a.hash ? "A" : "B") + " has hash " +
                                   hash_hex(out.hash_a != map.mesh_a.hash ? out.hash_a : out.hash_b) + ", the map was made for " +
                                   hash_hex(out.hash_a != map.mesh_a.hash ? map.mesh_a.hash : map.mesh_b.hash));
  }
  if (!w.set) w = std::move(edges_a);
  if (!w.set) w = std::move(edges_b);
  Certifier certifier(map, a, b, options);
  if (!w.set) w = certifier.run(out);
  if (!w.set) w = check_features(map, options.features, out);
  out.valid = !w.set;
  if (w.set) {
    out.check = w.check;
    out.cell = w.cell, out.node = w.node, out.face = w.face, out.edge_v0 = w.v0, out.edge_v1 = w.v1;
    out.message = std::string(to_string(w.check)) + ": " + w.message;
  }
  for (const MapNode& n : map.nodes)
    out.crossings += n.on_a.kind == MapPlace::Kind::edge && n.on_b.kind == MapPlace::Kind::edge;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

MapCertificate certify_map(const InterSurfaceMap& map, const MapCertifyOptions& options) {
  MapCertificate out = certify_map(map, map.mesh_a.points, map.mesh_a.triangles, map.mesh_b.points, map.mesh_b.triangles, options);
  return out;
}

MapCertificate certify_faces(const InterSurfaceMap& map, const std::vector<std::uint32_t>& faces_a) {
  MapCertifyOptions options;
  options.faces_a = faces_a;
  options.threads = 1;
  return certify_map(map, options);
}

}  // namespace ism
