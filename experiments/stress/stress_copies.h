// The modified copies of the stress suite (docs/stress.md): each is a mesh of the same
// surface whose correspondence with the original is known, so a map between the two
// can be scored against the truth.
//
//   isotropically_remeshed  CGAL Polygon_mesh_processing::isotropic_remeshing: a new
//                           connectivity on (nearly) the same surface;
//   decimated               CGAL Surface_mesh_simplification (edge collapse, Lindstrom-
//                           Turk cost and placement): fewer faces, vertices moved;
//   noised                  every vertex displaced along its normal: same connectivity;
//   rigidly_moved           rotated and translated: same connectivity and shape.
//
// Every function is deterministic (no clock, no global random state) and returns a mesh
// with compact indices, in the order mesh_points / mesh_triangles give.
#pragma once

#include <cstddef>
#include <cstdint>

#include "kernel/mesh.h"

namespace ism::experiments {

// The edge length of equilateral triangles that cover the mesh's area with 60 % of its
// face count: the remeshed copy's target, a coarser, new connectivity whatever the
// triangles look like (a mean edge length would follow a thin tube's long edges).
double remeshing_edge_length(const Mesh& mesh);

// Remeshed to edges of about `target_edge_length`, `iterations` rounds of split,
// collapse, flip and tangential relaxation, all edges (boundary included) remeshed.
Mesh isotropically_remeshed(const Mesh& mesh, double target_edge_length, unsigned iterations = 3);

// Edge collapses until fewer than `edge_count` edges remain (or no collapse keeps the
// topology). CGAL's link condition keeps the genus and the boundary loops.
Mesh decimated(const Mesh& mesh, std::size_t edge_count);

// Vertex i moved by amplitude * u_i along its normal (the area-weighted mean of its
// faces' normals), u_i uniform in [-1, 1] drawn from a counter-based generator keyed by
// `seed` and i, so the result does not depend on any other vertex.
Mesh noised(const Mesh& mesh, double amplitude, std::uint64_t seed);

// Rotated by 40 degrees about the axis (1, 2, 3) through the bounding-box centre, then
// translated by (1/2, -1/4, 1/8) times the bounding-box diagonal.
Mesh rigidly_moved(const Mesh& mesh);

}  // namespace ism::experiments
