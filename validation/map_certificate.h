// The map certificate: an exact, independent proof that an InterSurfaceMap
// (kernel/inter_surface_map.h) is a bijection between its meshes A and B (issue 7,
// checks 1-5; the mutual tessellation of Schreiner et al. 2004, slide 9).
//
// It shares no construction code with the algorithms: it reads the stored doubles
// and decides every question with one exact predicate. In face f = (c0, c1, c2) a
// node's place is a homogeneous 3-vector (vertex c_k -> e_k; edge {c_i, c_j} with
// weights w0, w1 -> w0 at slot i, w1 at slot j; a place in f -> its weights), so the
// orientation of three nodes in f is sgn det[p, q, r] (kernel/predicates.h,
// orientation_3_origin: CGAL Epick's filtered exact predicate). No epsilon anywhere.
//
// Checks, in order; the first failure is reported with its element:
//  meshes          the given meshes are the embedded ones (hash), oriented manifolds
//                  (every edge in one or two faces, opposite directions), face ids in range;
//  places          weights finite and > 0, ids in range, edge places name real edges;
//  vertex_location every vertex of A and of B is the place of exactly one node, every
//                  node is used by a cell and is expressible in the faces of its cells;
//  cell_orientation every fan triangle (n0, n_i, n_{i+1}) is strictly positive in the
//                  cell's face of A and of B (a cell positive in one frame whose segment
//                  along a mesh edge runs backwards in the other is reported as
//                  edge_crossings: the meshes disagree on the order of crossings);
//  face_tiling     per face of A and of B: every cell edge off the face's sides is met
//                  by exactly one reversed edge of another cell of that face, none twice;
//                  per side the segments run forward and chain corner to corner once;
//  edge_crossings  per side, the chain holds both corner nodes and every node placed on
//                  that edge (so the two faces of an edge list the same crossings in
//                  reverse order, both sorted along the edge); nodes on A's boundary
//                  are on B's boundary and vice versa;
//  partition       when stored: paths are simple chains of cell edges between their
//                  features' nodes, disjoint except at shared features; every patch is
//                  connected across non-path edges, has Euler characteristic 1 and only
//                  path or mesh-boundary edges on its boundary.
//
// Why this proves bijectivity. Let K be the abstract complex of the cells glued along
// equal node pairs. In a face f of A, the fan triangles are positive, interior edges
// cancel in pairs and the remaining boundary is exactly the boundary of f traversed
// once; so at every generic point of f the covering degree is 1 (the winding number
// of the boundary), and since every triangle is positive, exactly one triangle covers
// it: the cells tile f (interior nodes turn once; no separate winding test is needed).
// The chain check glues K across every edge of A exactly as A is glued, so K -> A is a
// homeomorphism; the same checks in B's frames make K -> B one. The map, linear on
// every fan triangle, is their composition: a bijection A -> B.
//
// Incremental use: options.faces_a restricts the per-cell and per-face work to the
// cells of the given faces of A and the faces of B those cells touch (a vertex's
// 1-ring image after a local change). Per-mesh preparation (hashes, edge tables) is
// still global, O(V + F).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "kernel/inter_surface_map.h"

namespace ism {

// The checks, in the order they run: X(name, what a failure of it means).
#define ISM_MAP_CHECKS(X)                                                        \
  X(meshes, "the meshes are not the map's meshes or not oriented manifolds")     \
  X(places, "a node's place is malformed")                                       \
  X(vertex_location, "a vertex or node is not located exactly once")            \
  X(cell_orientation, "a cell is not strictly counterclockwise in both meshes")  \
  X(face_tiling, "the cells of a face do not tile it")                           \
  X(edge_crossings, "the meshes disagree on the crossings along an edge")        \
  X(partition, "the partition is not a legal patch layout")                     \
  X(features, "a feature's node is not exactly its pair's vertices")

enum class MapCheck : std::uint8_t {
#define ISM_MAP_CHECK_ENUM(name, what) name,
  ISM_MAP_CHECKS(ISM_MAP_CHECK_ENUM)
#undef ISM_MAP_CHECK_ENUM
};

// "meshes", "places", ... as reports and JSON write them.
const char* to_string(MapCheck check);
// The one-line meaning of a failure of `check`.
const char* describe(MapCheck check);

struct MapCertifyOptions {
  // Empty: certify the whole map. Otherwise only the cells in these faces of A, the
  // faces of B they touch and those faces' cells (node checks stay global).
  std::vector<std::uint32_t> faces_a;
  int threads = 2;  // for the per-cell and per-face passes
  // Feature pairs the map must honour (vertex of A, vertex of B), in the order they
  // were given: feature k's node of the stored partition must be exactly vertex
  // features[k].first on A and features[k].second on B. Empty: not checked.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> features;
};

struct MapCertificate {
  bool valid = false;
  std::string kernel = "CGAL Epick: filtered exact predicates on the stored doubles";
  std::uint64_t hash_a = 0, hash_b = 0;  // of the given meshes
  // What was checked.
  std::size_t nodes = 0, cells = 0;
  std::size_t fan_triangles = 0;          // each tested in the face of A and of B
  std::size_t vertices_located = 0;       // vertices of A and B found as exactly one node
  std::size_t interior_edges_paired = 0;  // reversed pairs inside faces, A and B
  std::size_t boundary_segments = 0;      // cell edges along face sides, A and B
  std::size_t faces_tiled = 0;            // faces of A and B
  std::size_t crossings = 0;              // nodes on an edge of both meshes
  std::size_t paths = 0, patches = 0;
  std::size_t features = 0;  // feature pairs checked against their nodes
  double seconds = 0;
  // On failure: the first failed check, its element (-1 when not applicable) and why.
  MapCheck check = MapCheck::meshes;
  long long cell = -1, node = -1, face = -1;  // face: in the mesh the message names
  long long edge_v0 = -1, edge_v1 = -1;       // a mesh edge's vertices
  std::string message;
};

MapCertificate certify_map(const InterSurfaceMap& map, const std::vector<Point_3>& points_a,
                           const std::vector<Triangle>& tris_a, const std::vector<Point_3>& points_b,
                           const std::vector<Triangle>& tris_b, const MapCertifyOptions& options = {});

// Against the meshes embedded in the map.
MapCertificate certify_map(const InterSurfaceMap& map, const MapCertifyOptions& options = {});

// The incremental check: the cells touching these faces of A (e.g. the image of a
// vertex's 1-ring), through the same code as certify_map.
MapCertificate certify_faces(const InterSurfaceMap& map, const std::vector<std::uint32_t>& faces_a);

}  // namespace ism
