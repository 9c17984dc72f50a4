// Attribute transfer through an inter-surface map (Schreiner et al. 2004,
// applications: "attribute transfer"; Kanai et al. 2000 carry colours the same way).
//
// Every vertex of the target mesh is a node of the map, and its place on the source
// mesh (a vertex, an edge point or a face point with exact weights) says which source
// vertices it blends: the transferred value is the weighted average of theirs, the
// weights being the place's, normalized. So a vertex shared by both meshes gets its
// value exactly and the transfer is linear on every source face.
#pragma once

#include <vector>

#include "kernel/inter_surface_map.h"

namespace ism {

enum class MapSide { a = 0, b = 1 };

// Per-vertex values of the `from` mesh, `stride` numbers per vertex, carried to every
// vertex of the other mesh. \pre values.size() == stride * (vertices of from).
std::vector<double> transfer_vertex_values(const InterSurfaceMap& map, MapSide from, const std::vector<double>& values,
                                           std::size_t stride);

// Area-weighted vertex normals of an embedded mesh, unit length (zero for a vertex
// whose faces are all degenerate), 3 numbers per vertex.
std::vector<double> vertex_normals(const MapMesh& mesh);

// Each coordinate scaled to [0, 1] over the mesh's bounding box, 3 numbers per vertex:
// the usual "position as colour" that makes a correspondence visible.
std::vector<double> position_colors(const MapMesh& mesh);
// The same colours of other points (e.g. points on the mesh that are not vertices),
// still scaled over the mesh's bounding box.
std::vector<double> position_colors(const MapMesh& mesh, const std::vector<Point_3>& points);

}  // namespace ism
