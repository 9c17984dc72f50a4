// Lowering the stretch of a valid sphere embedding, for remeshing and octahedral
// geometry images, which sample the sphere uniformly: where an embedding squeezes a
// leg into a speck, a geometry image has no pixel for it.
//
// Sander et al. 2001's optimization carried to the sphere (as Praun and Hoppe 2003 do):
// vertices in turn, each moved along the descent direction of the L2 stretch of its
// faces (the chord triangles mapped to the surface; Sander's stretch weighted by surface
// area), by a backtracking line search that accepts a position only when the energy
// drops and every face of the vertex stays strictly positive, decided exactly
// (orientation_3_origin). So the embedding stays positive at every step; the caller
// certifies the result like any sphere map.
#pragma once

#include <vector>

#include "kernel/mesh.h"

namespace ism {

struct SphereStretchOptions {
  int passes = 100;        // sweeps over every vertex, at most
  double min_gain = 1e-4;  // stop when a sweep lowers the stretch by less than this fraction
};

struct SphereStretch {
  std::vector<Point_3> xyz;      // every face still positive
  double before = 0, after = 0;  // L2 stretch of sphere -> surface, 1 for a scaled isometry
  std::size_t moves = 0;         // accepted vertex moves
  int passes = 0;                // sweeps made
};

// \pre xyz is a sphere embedding of the closed genus-0 mesh with every face positive.
SphereStretch reduce_sphere_stretch(const Mesh& mesh, const std::vector<Point_3>& xyz,
                                    const SphereStretchOptions& options = {});

// The L2 stretch of the map from the embedding's chord triangles to the surface.
double sphere_l2_stretch(const Mesh& mesh, const std::vector<Point_3>& xyz);

}  // namespace ism
