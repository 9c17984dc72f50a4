#include "algorithms/ism/path_refinement.h"

#include <algorithm>
#include <array>

namespace ism {
namespace {

constexpr std::uint32_t none = 0xffffffffu;

bool holds(const std::vector<std::uint32_t>& sorted, std::uint32_t x) {
  return std::binary_search(sorted.begin(), sorted.end(), x);
}

bool face_has(const FaceCorners& c, std::uint32_t x) { return c[0] == x || c[1] == x || c[2] == x; }

// The live faces holding edge (a, b): one on the boundary, two inside.
std::vector<std::uint32_t> edge_faces(const MeshLevel& m, std::uint32_t a, std::uint32_t b) {
  std::vector<std::uint32_t> out;
  for (const std::uint32_t f : m.incident_faces(a))
    if (face_has(m.faces()[f], b)) out.push_back(f);
  return out;
}

// The paths that hold vertex v: the one it is inside, or those it ends (a feature).
std::vector<std::size_t> paths_at(const LevelPartition& p, std::uint32_t v) {
  std::vector<std::size_t> out;
  if (p.vertex_path[v] >= 0) {
    out.push_back(static_cast<std::size_t>(p.vertex_path[v]));
    return out;
  }
  for (std::size_t k = 0; k < p.paths.size(); ++k)
    if (p.paths[k].front() == v || p.paths[k].back() == v) out.push_back(k);
  return out;
}

bool on_path_edge(const LevelPartition& p, std::uint32_t a, std::uint32_t b) {
  for (const std::size_t k : paths_at(p, a)) {
    const std::vector<std::uint32_t>& chain = p.paths[k];
    for (std::size_t i = 0; i + 1 < chain.size(); ++i)
      if ((chain[i] == a && chain[i + 1] == b) || (chain[i] == b && chain[i + 1] == a)) return true;
  }
  return false;
}

}  // namespace

OriginalPaths original_paths(const std::vector<std::vector<std::uint32_t>>& chains, std::size_t vertices) {
  OriginalPaths out;
  out.vertex_path.assign(vertices, -1);
  out.chain_index.assign(vertices, 0);
  for (const std::vector<std::uint32_t>& chain : chains) out.chain_size.push_back(chain.size());
  for (std::size_t k = 0; k < chains.size(); ++k)
    for (std::size_t i = 1; i + 1 < chains[k].size(); ++i) {
      out.vertex_path[chains[k][i]] = static_cast<int>(k);
      out.chain_index[chains[k][i]] = static_cast<std::uint32_t>(i);
    }
  return out;
}

LevelPartition base_level_partition(const std::vector<std::vector<std::uint32_t>>& chains,
                                    const std::vector<int>& face_patch, std::size_t vertices) {
  LevelPartition out;
  for (const std::vector<std::uint32_t>& chain : chains) out.paths.push_back({chain.front(), chain.back()});
  out.face_patch = face_patch;
  out.vertex_path.assign(vertices, -1);
  return out;
}

std::optional<PushSite> push_site(const MeshLevel& level, const std::vector<int>& vertex_feature, std::size_t k,
                                  std::size_t i, bool left, const LevelPartition& partition) {
  const std::vector<std::uint32_t>& chain = partition.paths[k];
  if (i + 1 >= chain.size()) return std::nullopt;
  const std::uint32_t a = chain[i], b = chain[i + 1];
  const std::vector<std::uint32_t> faces = edge_faces(level, a, b);
  if (faces.size() != 2) return std::nullopt;  // a boundary edge stays on its path
  // The face on the left of a -> b runs a -> b in its corner order.
  const auto runs_a_to_b = [&](std::uint32_t f) {
    const FaceCorners& c = level.faces()[f];
    for (int e = 0; e < 3; ++e)
      if (c[e] == a && c[(e + 1) % 3] == b) return true;
    return false;
  };
  const std::uint32_t f = runs_a_to_b(faces[0]) == left ? faces[0] : faces[1], g = f == faces[0] ? faces[1] : faces[0];
  const FaceCorners& c = level.faces()[f];
  const std::uint32_t w = c[0] != a && c[0] != b ? c[0] : c[1] != a && c[1] != b ? c[1] : c[2];
  // w inside f's patch: then that patch minus f, and the other plus f, stay disks.
  if (vertex_feature[w] >= 0 || partition.vertex_path[w] >= 0) return std::nullopt;
  return PushSite{f, w, partition.face_patch[g]};
}

bool push_path(const MeshLevel& level, const std::vector<int>& vertex_feature, std::size_t k, std::size_t i, bool left,
               LevelPartition& partition) {
  const std::optional<PushSite> site = push_site(level, vertex_feature, k, i, left, partition);
  if (!site) return false;
  std::vector<std::uint32_t>& chain = partition.paths[k];
  chain.insert(chain.begin() + static_cast<std::ptrdiff_t>(i + 1), site->vertex);
  partition.vertex_path[site->vertex] = static_cast<int>(k);
  partition.face_patch[site->face] = site->joins;
  return true;
}

std::optional<LiftSite> lift_site(const MeshLevel& level, std::size_t k, std::size_t i, const LevelPartition& partition) {
  const std::vector<std::uint32_t>& chain = partition.paths[k];
  if (i == 0 || i + 1 >= chain.size()) return std::nullopt;
  const std::uint32_t a = chain[i - 1], v = chain[i], b = chain[i + 1];
  // The face (a, v, b), alone on its side of the path at v.
  std::uint32_t f = none;
  for (const std::uint32_t h : level.incident_faces(v))
    if (face_has(level.faces()[h], a) && face_has(level.faces()[h], b)) f = h;
  if (f == none) return std::nullopt;
  // Edge (a, b) on no path and inside the mesh: the path can take it.
  if (on_path_edge(partition, a, b) || edge_faces(level, a, b).size() != 2) return std::nullopt;
  // v's other faces lie on the path's other side, in one patch: f joins it.
  int other = -1;
  for (const std::uint32_t h : level.incident_faces(v))
    if (h != f) other = partition.face_patch[h];
  if (other < 0) return std::nullopt;
  return LiftSite{f, other};
}

bool lift_path(const MeshLevel& level, std::size_t k, std::size_t i, LevelPartition& partition) {
  const std::optional<LiftSite> site = lift_site(level, k, i, partition);
  if (!site) return false;
  std::vector<std::uint32_t>& chain = partition.paths[k];
  partition.vertex_path[chain[i]] = -1;
  chain.erase(chain.begin() + static_cast<std::ptrdiff_t>(i));
  partition.face_patch[site->face] = site->joins;
  return true;
}

bool carry_through_split(const MeshLevel& finer, const VertexSplit& split, const OriginalPaths& original,
                         LevelPartition& partition) {
  const std::uint32_t s = split.kept, u = split.removed;
  const std::vector<std::uint32_t> near_s = finer.neighbours(s), near_u = finer.neighbours(u);
  // Whether x -> first of a route exists on the finer level.
  const auto joins = [&](std::uint32_t x, std::uint32_t end) { return holds(end == s ? near_s : near_u, x); };
  using Route = std::vector<std::uint32_t>;  // what replaces s in a chain
  std::size_t u_uses = 0;
  for (const std::size_t k : paths_at(partition, s)) {
    std::vector<std::uint32_t>& chain = partition.paths[k];
    // Every place of s in the chain, last first (a loop path holds a feature twice).
    std::vector<std::size_t> at;
    for (std::size_t i = 0; i < chain.size(); ++i)
      if (chain[i] == s) at.push_back(i);
    for (auto it = at.rbegin(); it != at.rend(); ++it) {
      const std::size_t i = *it;
      const std::uint32_t before = i > 0 ? chain[i - 1] : none, after = i + 1 < chain.size() ? chain[i + 1] : none;
      // Routes in the original partition's preference: with u where it was on this
      // path (the original chain's order kept), else without u.
      const std::size_t size = chain.size();
      const auto original_index = [&](std::size_t position, std::uint32_t v) -> long long {
        if (position == 0) return 0;
        if (position + 1 == size) return static_cast<long long>(original.chain_size[k]) - 1;
        return original.vertex_path[v] == static_cast<int>(k) ? static_cast<long long>(original.chain_index[v]) : -1LL;
      };
      const long long index_u =
          original.vertex_path[u] == static_cast<int>(k) ? static_cast<long long>(original.chain_index[u]) : -1LL;
      const auto keeps_order = [&](const Route& r) {
        std::vector<long long> order;
        if (before != none) order.push_back(original_index(i - 1, before));
        for (const std::uint32_t v : r) order.push_back(v == s ? original_index(i, s) : index_u);
        if (after != none) order.push_back(original_index(i + 1, after));
        long long last = -1;
        for (const long long x : order) {
          if (x < 0) continue;  // not on this path originally: no order to keep
          if (x <= last) return false;
          last = x;
        }
        return true;
      };
      // Where a move put s or a neighbour of it on this path, the original has no place
      // for u there: one-vertex routes first, as for a u the path never had (a route
      // through both could run the path around a face, (before, s, u) or (s, u,
      // after), drawn as a sliver between three points of its chart's side).
      const bool moved_here = original_index(i, s) < 0 || (before != none && original_index(i - 1, before) < 0) ||
                              (after != none && original_index(i + 1, after) < 0);
      std::vector<Route> routes{{s, u}, {u, s}, {u}, {s}};
      if (index_u < 0 || moved_here) routes = {{s}, {u}, {s, u}, {u, s}};
      else std::stable_partition(routes.begin(), routes.end(), [&](const Route& r) { return r.size() == 2 && keeps_order(r); });
      const Route* chosen = nullptr;
      for (const Route& r : routes) {
        // A feature stays the end of its paths.
        if ((i == 0 && r.front() != s) || (i + 1 == chain.size() && r.back() != s)) continue;
        if (before != none && !joins(before, r.front())) continue;
        if (after != none && !joins(after, r.back())) continue;
        chosen = &r;
        break;
      }
      if (!chosen) return false;
      u_uses += static_cast<std::size_t>(std::count(chosen->begin(), chosen->end(), u));
      chain.erase(chain.begin() + static_cast<std::ptrdiff_t>(i));
      chain.insert(chain.begin() + static_cast<std::ptrdiff_t>(i), chosen->begin(), chosen->end());
      const bool inner = i > 0 && i + 1 < chain.size();
      if (std::find(chosen->begin(), chosen->end(), u) != chosen->end()) partition.vertex_path[u] = static_cast<int>(k);
      if (inner && std::find(chosen->begin(), chosen->end(), s) == chosen->end()) partition.vertex_path[s] = -1;
    }
  }
  // u is no feature: on one path at most, once.
  if (u_uses > 1) return false;
  // The recreated faces take the patch across an edge on no path (the other recreated
  // face's, when that is all there is).
  std::vector<std::uint32_t> recreated;
  for (const VertexSplit::RemovedFace& r : split.removed_faces) {
    recreated.push_back(r.face);
    partition.face_patch[r.face] = -1;
  }
  for (int pass = 0; pass < 2; ++pass)
    for (const std::uint32_t f : recreated) {
      const FaceCorners& c = finer.faces()[f];
      int patch = -1;
      for (int e = 0; e < 3; ++e) {
        const std::uint32_t a = c[e], b = c[(e + 1) % 3];
        if (on_path_edge(partition, a, b)) continue;
        for (const std::uint32_t g : edge_faces(finer, a, b)) {
          if (g == f) continue;
          const bool other_recreated = std::find(recreated.begin(), recreated.end(), g) != recreated.end();
          if (other_recreated && pass == 0) continue;
          const int q = partition.face_patch[g];
          if (q < 0) continue;
          if (patch >= 0 && patch != q) return false;  // a path is missing between them
          patch = q;
        }
      }
      if (pass == 0) partition.face_patch[f] = patch;
      else if (partition.face_patch[f] < 0) partition.face_patch[f] = patch;
    }
  for (const std::uint32_t f : recreated)
    if (partition.face_patch[f] < 0) return false;
  // Around s and u, paths separate exactly the faces of different patches, and the
  // mesh boundary runs along paths.
  for (const std::uint32_t v : {s, u})
    for (const std::uint32_t w : v == s ? near_s : near_u) {
      const std::vector<std::uint32_t> faces = edge_faces(finer, v, w);
      const bool path = on_path_edge(partition, v, w);
      const bool apart = faces.size() == 1 || partition.face_patch[faces[0]] != partition.face_patch[faces[1]];
      if (path != apart) return false;
    }
  return true;
}

}  // namespace ism
