// Mesh: the one halfedge mesh type every algorithm works on, a CGAL Surface_mesh
// over the input-double kernel (exact predicates, inexact constructions).
//
// Invariant of meshes built here: vertex i is the file's vertex i, face j is the
// soup's triangle j, and every face keeps the soup's corner order.
#pragma once

#include <CGAL/Surface_mesh.h>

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

// Reads a mesh file and builds its halfedge mesh; InputError when the file cannot
// be read, PreconditionError (with the file name) when it is not a consistently
// oriented manifold.
Mesh read_mesh(const std::string& path);

}  // namespace ism
