// Dijkstra on a Steiner graph (Kanai et al. 2000, "Approximate shortest path"), with
// the constraints the partition tracer needs: vertices that may not be passed through,
// and "sectors" at the two endpoints (the path must leave the source into, and enter
// the target from, given faces of their stars). Distances are doubles: they only rank
// paths, they decide no topology.
#pragma once

#include <optional>
#include <vector>

#include "algorithms/geodesic/steiner_graph.h"
#include "kernel/surface_point.h"

namespace ism {

// A path on the graph's mesh: points[0] is the source vertex, points.back() the target;
// segment i (points[i] -> points[i+1]) crosses faces[i], or runs along an edge when
// faces[i] is null (then along[i] is that halfedge, pointing forward).
struct TracedPath {
  std::vector<SurfacePoint> points;
  std::vector<Face_index> faces;
  std::vector<Halfedge_index> along;
  double length = 0.0;
};

struct PathQuery {
  Vertex_index source;
  std::vector<Vertex_index> targets;              // reached, never passed through
  const std::vector<char>* blocked_vertex = nullptr;  // by vertex index; never passed through
  const std::vector<char>* source_faces = nullptr;    // by face index; null = any face
  const std::vector<char>* target_faces = nullptr;    // by face index; null = any face
  bool stop_at_first_target = true;
};

// One entry per target (same order): the shortest path, or nothing when the target
// cannot be reached. Deterministic: ties are broken by node id.
std::vector<std::optional<TracedPath>> trace_shortest_paths(const SteinerGraph& graph, const PathQuery& query);

}  // namespace ism
