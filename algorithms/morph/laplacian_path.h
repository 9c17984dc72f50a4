// The Laplacian vertex path with per-vertex transition times (Alexa 2002, section
// 5.7.1, after Alexa 2001, "Local control for mesh morphing"): each vertex's Laplacian
// coordinate d_i = sum_j (x_i - x_j) over its neighbours is interpolated by the vertex's
// own local time s_i(t) = clamp((t - start_i) / (end_i - start_i), 0, 1), and the frame
// is the shape whose Laplacian coordinates come closest to those in least squares
// (min |L x - d(t)|, L the graph Laplacian of the morph mesh; the normal equations are
// factorized once; one vertex per component follows its own local linear path). Parts of the shape can so change before others while the surface stays
// smooth in between. With one schedule for every vertex the path is the linear one.
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "algorithms/morph/vertex_paths.h"
#include "kernel/inter_surface_map.h"

namespace ism {

struct TransitionTimes {
  std::vector<double> start, end;  // per morph vertex; 0 <= start <= end <= 1
};

// Every vertex from t = 0 to t = 1.
TransitionTimes uniform_times(std::size_t vertices);

// Times given per vertex of the map's mesh A, carried to every morph vertex (map node)
// by the weights of its place on A. \pre one entry per vertex of A, 0 <= start <= end <= 1.
TransitionTimes times_from_mesh_a(const InterSurfaceMap& map, const std::vector<double>& start,
                                  const std::vector<double>& end);

// A schedule per vertex of A that grows from `seeds` (vertices of A): a vertex at
// shortest edge-path distance d from the nearest seed (edge lengths on A; d_max the
// largest) changes during [start, start + window] with start = (1 - window) d / d_max,
// so the change spreads over the surface from the seeds. Vertices no seed reaches change
// last. \pre 0 < window <= 1; every seed a vertex of A. Returns {start, end}.
std::pair<std::vector<double>, std::vector<double>> schedule_grown_from(const MapMesh& a,
                                                                        const std::vector<Index>& seeds,
                                                                        double window);

// \throw PreconditionError when the times are not one valid pair per vertex.
std::unique_ptr<VertexPaths> make_laplacian_paths(const MorphMesh& morph, TransitionTimes times);

}  // namespace ism
