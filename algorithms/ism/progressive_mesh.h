// ProgressiveMesh: a mesh held as its coarsest state (the base mesh) and the vertex
// splits that refine it back to full resolution exactly (Hoppe 1996, progressive
// meshes; Schreiner et al. 2004, slide 10: "we create progressive mesh
// representations of both meshes, resulting in two base meshes with identical
// connectivities").
//
// The representation is a face list with stable ids: vertex v and face f of every
// level are vertex v and face f of the full-resolution mesh. A collapse of `removed`
// into `kept` deletes the faces that hold both and writes `kept` into the corner slot
// of `removed` in the others; its VertexSplit records exactly that, so undoing it
// restores the finer level bit for bit (positions never change: a halfedge collapse
// moves no vertex).
//
// Invariants of a MeshLevel reached by applying collapses to the full mesh: every live
// face has three distinct live corners; incident_faces(v) lists the live faces holding
// v in increasing id; corner orders (orientation) are those of the full mesh.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "kernel/kernels.h"
#include "kernel/surface_point.h"

namespace ism {

using FaceCorners = std::array<std::uint32_t, 3>;

struct VertexSplit {
  std::uint32_t removed = 0, kept = 0;  // the collapse moved `removed` onto `kept`
  struct RemovedFace {
    std::uint32_t face = 0;
    FaceCorners corners{};  // as they were just before the collapse
  };
  struct ChangedCorner {
    std::uint32_t face = 0;
    std::uint8_t slot = 0;  // corner slot that held `removed` and holds `kept` after
  };
  std::vector<RemovedFace> removed_faces;      // increasing face id
  std::vector<ChangedCorner> changed_corners;  // increasing face id
  // Where `removed` lies on the coarser level (just after the collapse): in_face over a
  // live face of that level, Face_index = face id, weights over its corners in slot
  // order, non-negative (a zero weight puts it on an edge, e.g. on its path).
  SurfacePoint place = SurfacePoint::on_vertex(Vertex_index(0));
  bool flips_normal = false;  // allowed only by the relaxed phase (see simplification)
};

struct ProgressiveMesh {
  std::vector<Point_3> points;        // full resolution, by vertex id
  std::vector<FaceCorners> faces;     // full resolution, by face id
  std::vector<VertexSplit> collapses; // in the order they were applied, full -> base
};

class MeshLevel {
 public:
  // The full-resolution level.
  MeshLevel(std::vector<FaceCorners> faces, std::size_t vertices);

  void collapse(const VertexSplit& s);  // \pre s is the next collapse from this level
  void split(const VertexSplit& s);     // \pre s is the last collapse applied

  const std::vector<FaceCorners>& faces() const { return faces_; }
  bool face_alive(std::uint32_t f) const { return face_alive_[f] != 0; }
  bool vertex_alive(std::uint32_t v) const { return vertex_alive_[v] != 0; }
  const std::vector<std::uint32_t>& incident_faces(std::uint32_t v) const { return incident_[v]; }
  std::vector<std::uint32_t> neighbours(std::uint32_t v) const;  // the live vertices adjacent to v, increasing
  std::size_t live_faces() const { return live_faces_; }
  std::size_t live_vertices() const { return live_vertices_; }
  // Live faces in increasing id, corners as stored.
  std::vector<std::pair<std::uint32_t, FaceCorners>> live_face_list() const;

 private:
  std::vector<FaceCorners> faces_;
  std::vector<char> face_alive_, vertex_alive_;
  std::vector<std::vector<std::uint32_t>> incident_;
  std::size_t live_faces_ = 0, live_vertices_ = 0;
};

// The level after the first `count` collapses of pm (0 = full resolution).
MeshLevel level_after(const ProgressiveMesh& pm, std::size_t count);

}  // namespace ism
