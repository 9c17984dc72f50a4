// Morphing through an inter-surface map: Kanai's merged interpolation mesh with two
// geometries (Kanai et al. 2000, "Combining two embeddings"; Alexa 2002, section 5,
// linear vertex paths).
//
// The morph mesh's vertices are the map's nodes and its triangles the cells' fans
// (kernel/inter_surface_map.h), so the same connectivity carries both shapes: at t = 0
// every vertex sits on A's surface (the exact point of its place, rounded once to
// nearest; a vertex of A is its own doubles), at t = 1 on B's.
#pragma once

#include <vector>

#include "kernel/inter_surface_map.h"
#include "kernel/triangle_soup.h"

namespace ism {

struct MorphMesh {
  std::vector<Point_3> on_a, on_b;  // per map node
  std::vector<Triangle> triangles;  // the fans of the cells, counterclockwise
};

// The exact point of a place on an embedded mesh, rounded once to nearest.
Point_3 place_position(const MapPlace& place, const MapMesh& mesh);

MorphMesh morph_mesh(const InterSurfaceMap& map);

// The frame at time t in [0, 1]: (1 - t) a + t b per vertex; t = 0 and t = 1 return
// the end shapes bit for bit. \pre 0 <= t <= 1.
std::vector<Point_3> morph_frame(const MorphMesh& morph, double t);

}  // namespace ism
