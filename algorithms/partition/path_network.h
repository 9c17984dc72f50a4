// The path network on one refined mesh (ISM 2004, "Consistent mesh partitioning"):
// features are refined vertices, paths are chains of refined halfedges between
// features, network edges are the edges of paths (boundary loops of the mesh are
// paths too). Everything here is combinatorial, hence exact: the cyclic order of paths
// around a feature comes from the halfedge rotation, a "sector" is the gap between two
// consecutive path ends around a feature, and network faces are the connected
// components of refined faces across non-network edges.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "algorithms/partition/refined_mesh.h"
#include "kernel/mesh_partition.h"

namespace ism {

struct NetworkSide {
  RefinedMesh r;
  std::vector<int> edge_path;       // by refined edge: path id, -1 off the network
  std::vector<int> vertex_feature;  // by refined vertex: feature id, -1 otherwise
  std::vector<char> vertex_network; // by refined vertex: on some path or a feature
  std::vector<Vertex_index> feature_vertex;               // by feature id
  std::vector<std::vector<Halfedge_index>> path_halfedges;  // by path id, from -> to
};

// A path end at a feature: end 0 = the path leaves its `from`, 1 = it arrives at `to`.
struct PathEnd {
  int path = -1;
  int end = 0;
  bool operator==(const PathEnd& o) const { return path == o.path && end == o.end; }
};

NetworkSide make_network_side(const Mesh& original);
// Keeps the per-element arrays as long as the refined mesh.
void grow_network_side(NetworkSide& s);
int add_feature(NetworkSide& s, Vertex_index v);
// \pre the halfedges form a chain between two features through non-network vertices.
void add_network_path(NetworkSide& s, int path, const std::vector<Halfedge_index>& halfedges);

// The path end of a network halfedge leaving a feature.
PathEnd path_end_of(const NetworkSide& s, Halfedge_index leaving);
// The path ends around feature vertex v, counterclockwise (a boundary vertex starts
// after the border).
std::vector<PathEnd> rotation_at(const NetworkSide& s, Vertex_index v);
// The sector of face f (a face of v's star): the path end just clockwise of f, nothing
// when no path touches v.
std::optional<PathEnd> sector_of(const NetworkSide& s, Vertex_index v, Face_index f);
// The faces of v's star in the sector that starts after `key` (all of them when no
// key), as a mask over refined faces.
std::vector<char> sector_faces(const NetworkSide& s, Vertex_index v, const std::optional<PathEnd>& key);

struct NetworkFace {
  long long euler = 0;  // of the open region: faces - inner edges - inner vertices
  std::vector<std::vector<PatchSide>> walks;  // boundary walks, region on the left
  bool is_disk() const { return euler == 1 && walks.size() <= 1; }
  std::size_t sides() const { return walks.empty() ? 0 : walks[0].size(); }
};

struct NetworkFaces {
  std::vector<int> face_label;  // by refined face
  std::vector<NetworkFace> faces;
};

// Labels follow the smallest refined face index of each component; walks start at
// their smallest (path, reversed) side. Deterministic.
NetworkFaces network_faces(const NetworkSide& s);

}  // namespace ism
