// Mesh: the one halfedge mesh type every algorithm works on, a CGAL Surface_mesh
// over the input-double kernel (exact predicates, inexact constructions).
//
// Invariant of meshes built here: vertex i is the file's vertex i, face j is the
// soup's triangle j, and every face keeps the soup's corner order.
#pragma once

#include <CGAL/Surface_mesh.h>

#include <array>
#include <vector>

#include "kernel/kernels.h"
#include "kernel/triangle_soup.h"

namespace ism {

using Mesh = CGAL::Surface_mesh<Point_3>;
using Vertex_index = Mesh::Vertex_index;
using Halfedge_index = Mesh::Halfedge_index;
using Edge_index = Mesh::Edge_index;
using Face_index = Mesh::Face_index;

// Builds the halfedge mesh of a soup.
// \pre the soup is manifold and consistently oriented, without duplicate faces
//      (see analyze_topology); \throw PreconditionError naming the first face that
//      cannot be added otherwise.
Mesh build_mesh(const TriangleSoup& soup);

// The halfedges leaving v in counterclockwise order (the face left of out[k] is
// (v, target(out[k]), target(out[k+1]))). For a boundary vertex the list starts with
// the halfedge that has the border on its right and ends with the border halfedge
// leaving v, so consecutive pairs are exactly v's faces.
std::vector<Halfedge_index> outgoing_halfedges_ccw(const Mesh& mesh, Vertex_index v);

// The same halfedges in the same order, handed to visit(h) one by one (no list is
// built: for loops run once per vertex of a large mesh).
template <class Visit>
void for_each_outgoing_ccw(const Mesh& mesh, Vertex_index v, Visit&& visit) {
  // halfedge(v) points to v and, on the boundary, is a border halfedge.
  const Halfedge_index first = mesh.opposite(mesh.halfedge(v));
  Halfedge_index h = first;
  do {
    visit(h);
    if (mesh.is_border(h)) break;
    h = mesh.opposite(mesh.prev(h));
  } while (h != first);
}

// The corners of face f in the order target(halfedge(f)), then following next()
// (the order SurfacePoint's face weights refer to).
std::array<Vertex_index, 3> face_corners(Face_index f, const Mesh& mesh);

// The faces as 0-based vertex triples in face order, in face_corners' order.
std::vector<Triangle> mesh_triangles(const Mesh& mesh);

// The vertex positions in vertex order.
std::vector<Point_3> mesh_points(const Mesh& mesh);

// Reads a mesh file and builds its halfedge mesh; InputError when the file cannot
// be read, PreconditionError (with the file name) when it is not a consistently
// oriented manifold.
Mesh read_mesh(const std::string& path);

// read_mesh for the two meshes of a map: also refuses exactly degenerate faces
// (collinear corners, coincident corners included), InputError naming the first. The
// map certificate proves a bijection of the triangles as the files give them, which is
// a bijection of the surfaces in space only when no triangle is flat.
Mesh read_mesh_to_map(const std::string& path);

struct TopologyReport;
// The same refusal for a mesh already analyzed (kernel/topology.h).
void require_nondegenerate_faces(const TopologyReport& topology, const std::string& path);

}  // namespace ism
