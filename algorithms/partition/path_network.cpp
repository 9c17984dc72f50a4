#include "algorithms/partition/path_network.h"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace ism {

NetworkSide make_network_side(const Mesh& original) {
  NetworkSide s;
  s.r = make_refined_mesh(original);
  grow_network_side(s);
  return s;
}

void grow_network_side(NetworkSide& s) {
  s.edge_path.resize(s.r.mesh.number_of_edges(), -1);
  s.vertex_feature.resize(s.r.mesh.number_of_vertices(), -1);
  s.vertex_network.resize(s.r.mesh.number_of_vertices(), 0);
}

int add_feature(NetworkSide& s, Vertex_index v) {
  grow_network_side(s);
  const int id = static_cast<int>(s.feature_vertex.size());
  s.feature_vertex.push_back(v);
  s.vertex_feature[v.idx()] = id;
  s.vertex_network[v.idx()] = 1;
  return id;
}

void add_network_path(NetworkSide& s, int path, const std::vector<Halfedge_index>& halfedges) {
  grow_network_side(s);
  if (s.path_halfedges.size() <= static_cast<std::size_t>(path)) s.path_halfedges.resize(path + 1);
  s.path_halfedges[path] = halfedges;
  for (Halfedge_index h : halfedges) {
    s.edge_path[s.r.mesh.edge(h).idx()] = path;
    s.vertex_network[s.r.mesh.source(h).idx()] = 1;
    s.vertex_network[s.r.mesh.target(h).idx()] = 1;
  }
}

PathEnd path_end_of(const NetworkSide& s, Halfedge_index leaving) {
  const Mesh& m = s.r.mesh;
  const int p = s.edge_path[m.edge(leaving).idx()];
  if (p < 0) return {};
  const auto& hs = s.path_halfedges[p];
  if (hs.front() == leaving) return {p, 0};
  if (hs.back() == m.opposite(leaving)) return {p, 1};
  throw std::logic_error("path_end_of: the halfedge does not leave an end of its path");
}

std::vector<PathEnd> rotation_at(const NetworkSide& s, Vertex_index v) {
  std::vector<PathEnd> ends;
  for (Halfedge_index h : outgoing_halfedges_ccw(s.r.mesh, v)) {
    if (s.edge_path[s.r.mesh.edge(h).idx()] >= 0) ends.push_back(path_end_of(s, h));
  }
  return ends;
}

std::optional<PathEnd> sector_of(const NetworkSide& s, Vertex_index v, Face_index f) {
  const Mesh& m = s.r.mesh;
  const std::vector<Halfedge_index> out = outgoing_halfedges_ccw(m, v);
  std::size_t k = 0;
  while (k < out.size() && m.face(out[k]) != f) ++k;
  if (k == out.size()) throw std::logic_error("sector_of: the face is not around the vertex");
  // The face left of out[k] lies after out[k]; walk clockwise to the first path end.
  for (std::size_t step = 0; step < out.size(); ++step) {
    const Halfedge_index h = out[(k + out.size() - step) % out.size()];
    if (s.edge_path[m.edge(h).idx()] >= 0) return path_end_of(s, h);
  }
  return std::nullopt;
}

std::vector<char> sector_faces(const NetworkSide& s, Vertex_index v, const std::optional<PathEnd>& key) {
  const Mesh& m = s.r.mesh;
  std::vector<char> mask(m.number_of_faces(), 0);
  const std::vector<Halfedge_index> out = outgoing_halfedges_ccw(m, v);
  for (Halfedge_index h : out) {
    const Face_index f = m.face(h);
    if (f != Face_index() && sector_of(s, v, f) == key) mask[f.idx()] = 1;
  }
  return mask;
}

NetworkFaces network_faces(const NetworkSide& s) {
  const Mesh& m = s.r.mesh;
  NetworkFaces out;
  out.face_label.assign(m.number_of_faces(), -1);
  std::vector<Face_index> stack;
  for (Face_index f0 : m.faces()) {
    if (out.face_label[f0.idx()] >= 0) continue;
    const int label = static_cast<int>(out.faces.size());
    out.faces.emplace_back();
    out.face_label[f0.idx()] = label;
    stack.push_back(f0);
    while (!stack.empty()) {
      const Face_index f = stack.back();
      stack.pop_back();
      out.faces[label].euler += 1;
      for (Halfedge_index h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
        if (s.edge_path[m.edge(h).idx()] >= 0) continue;
        const Face_index g = m.face(m.opposite(h));
        if (g == Face_index() || out.face_label[g.idx()] >= 0) continue;
        out.face_label[g.idx()] = label;
        stack.push_back(g);
      }
    }
  }
  for (Edge_index e : m.edges()) {
    if (s.edge_path[e.idx()] >= 0) continue;
    const Face_index f = m.face(m.halfedge(e));
    out.faces[out.face_label[(f != Face_index() ? f : m.face(m.opposite(m.halfedge(e)))).idx()]].euler -= 1;
  }
  for (Vertex_index v : m.vertices()) {
    if (s.vertex_network[v.idx()]) continue;
    const Face_index f = m.face(m.halfedge(v));
    out.faces[out.face_label[(f != Face_index() ? f : m.face(m.opposite(m.halfedge(v)))).idx()]].euler += 1;
  }
  // Boundary walks: side -> next side around the region on its left.
  std::map<std::pair<int, bool>, std::pair<int, bool>> next_side;
  std::map<std::pair<int, bool>, int> side_label;
  for (std::size_t p = 0; p < s.path_halfedges.size(); ++p) {
    const auto& hs = s.path_halfedges[p];
    if (hs.empty()) continue;
    for (bool reversed : {false, true}) {
      const Halfedge_index first = reversed ? m.opposite(hs.back()) : hs.front();
      const Halfedge_index last = reversed ? m.opposite(hs.front()) : hs.back();
      if (m.face(first) == Face_index()) continue;  // the border side of a boundary path
      Halfedge_index h = m.next(last);
      while (s.edge_path[m.edge(h).idx()] < 0) h = m.next(m.opposite(h));
      const PathEnd e = path_end_of(s, h);
      next_side[{static_cast<int>(p), reversed}] = {e.path, e.end == 1};
      side_label[{static_cast<int>(p), reversed}] = out.face_label[m.face(first).idx()];
    }
  }
  std::map<std::pair<int, bool>, bool> seen;
  for (const auto& [start, label] : side_label) {
    if (seen[start]) continue;
    std::vector<PatchSide> walk;
    std::pair<int, bool> x = start;
    while (!seen[x]) {
      seen[x] = true;
      walk.push_back({static_cast<std::uint32_t>(x.first), x.second});
      x = next_side.at(x);
    }
    out.faces[label].walks.push_back(walk);
  }
  return out;
}

}  // namespace ism
