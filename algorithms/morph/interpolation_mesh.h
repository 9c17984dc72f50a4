// Kanai's interpolation mesh F_c (Kanai et al. 2000, "Combining two embeddings"): the
// mutual tessellation's cells triangulated, with two 3D geometries for the same
// connectivity: geometry 0 on A's surface, geometry 1 on B's. Linear interpolation
// between them is the morph.
//
// Built as the map of the overlay (algorithms/map/map_from_overlay.h) and its morph
// mesh (algorithms/morph/morph.h): node i of the tessellation is vertex i; cells are
// fanned from a corner whose fan is strictly positive after rounding, or split around
// an added centroid vertex when none is (counted in `centroids`). Positions are the
// exact surface points rounded once, to doubles, for output.
#pragma once

#include <vector>

#include "kernel/inter_surface_map.h"
#include "kernel/kernels.h"
#include "kernel/mesh.h"
#include "kernel/mutual_tessellation.h"
#include "kernel/triangle_soup.h"

namespace ism {

struct InterpolationMesh {
  std::vector<Point_3> on_a, on_b;  // per vertex: its position on A's and on B's surface
  std::vector<Triangle> triangles;  // counterclockwise in the common domain
  std::size_t centroids = 0;        // vertices added at cell centroids
};

// \pre `m` was built from embeddings of mesh_a and mesh_b (same vertex numbering).
InterpolationMesh interpolation_mesh(const MutualTessellation& m, const Mesh& mesh_a, const Mesh& mesh_b);

// The same from the overlay's map already built (algorithms/map/map_from_overlay.h,
// with its node_of and centroid count), e.g. once it has been certified.
InterpolationMesh interpolation_mesh(const InterSurfaceMap& map, const std::vector<std::uint32_t>& node_of,
                                     std::size_t centroids);

// The same for a sphere overlay. A point of the sphere corresponds to the surface
// point that its ray meets in the flat triangle of the face holding it (the central
// projection that the sphere certificate checks), so an arc point maps to the mesh
// edge at the parameter where its ray crosses the edge's chord.
InterpolationMesh sphere_interpolation_mesh(const MutualTessellation& m, const Mesh& mesh_a, const Mesh& mesh_b);

}  // namespace ism
