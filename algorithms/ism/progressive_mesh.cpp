#include "algorithms/ism/progressive_mesh.h"

#include <algorithm>

namespace ism {
namespace {

void insert_sorted(std::vector<std::uint32_t>& list, std::uint32_t f) {
  list.insert(std::lower_bound(list.begin(), list.end(), f), f);
}

void erase_sorted(std::vector<std::uint32_t>& list, std::uint32_t f) {
  const auto it = std::lower_bound(list.begin(), list.end(), f);
  if (it != list.end() && *it == f) list.erase(it);
}

}  // namespace

MeshLevel::MeshLevel(std::vector<FaceCorners> faces, std::size_t vertices)
    : faces_(std::move(faces)),
      face_alive_(faces_.size(), 1),
      vertex_alive_(vertices, 0),
      incident_(vertices),
      live_faces_(faces_.size()) {
  for (std::uint32_t f = 0; f < faces_.size(); ++f)
    for (const std::uint32_t v : faces_[f]) {
      incident_[v].push_back(f);
      vertex_alive_[v] = 1;
    }
  live_vertices_ = static_cast<std::size_t>(std::count(vertex_alive_.begin(), vertex_alive_.end(), 1));
}

void MeshLevel::collapse(const VertexSplit& s) {
  for (const VertexSplit::RemovedFace& r : s.removed_faces) {
    face_alive_[r.face] = 0;
    --live_faces_;
    for (const std::uint32_t v : faces_[r.face]) erase_sorted(incident_[v], r.face);
  }
  for (const VertexSplit::ChangedCorner& c : s.changed_corners) {
    faces_[c.face][c.slot] = s.kept;
    insert_sorted(incident_[s.kept], c.face);
  }
  incident_[s.removed].clear();
  vertex_alive_[s.removed] = 0;
  --live_vertices_;
}

void MeshLevel::split(const VertexSplit& s) {
  vertex_alive_[s.removed] = 1;
  ++live_vertices_;
  for (const VertexSplit::ChangedCorner& c : s.changed_corners) {
    faces_[c.face][c.slot] = s.removed;
    erase_sorted(incident_[s.kept], c.face);
    insert_sorted(incident_[s.removed], c.face);
  }
  for (const VertexSplit::RemovedFace& r : s.removed_faces) {
    faces_[r.face] = r.corners;
    face_alive_[r.face] = 1;
    ++live_faces_;
    for (const std::uint32_t v : r.corners) insert_sorted(incident_[v], r.face);
  }
}

std::vector<std::pair<std::uint32_t, FaceCorners>> MeshLevel::live_face_list() const {
  std::vector<std::pair<std::uint32_t, FaceCorners>> out;
  out.reserve(live_faces_);
  for (std::uint32_t f = 0; f < faces_.size(); ++f)
    if (face_alive_[f]) out.emplace_back(f, faces_[f]);
  return out;
}

std::vector<std::uint32_t> MeshLevel::neighbours(std::uint32_t v) const {
  std::vector<std::uint32_t> out;
  for (const std::uint32_t f : incident_[v])
    for (const std::uint32_t w : faces_[f])
      if (w != v) out.push_back(w);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

MeshLevel level_after(const ProgressiveMesh& pm, std::size_t count) {
  MeshLevel level(pm.faces, pm.points.size());
  for (std::size_t i = 0; i < count && i < pm.collapses.size(); ++i) level.collapse(pm.collapses[i]);
  return level;
}

}  // namespace ism
