// A mesh refined so that traced paths run along its edges (Kanai et al. 2000, "cutting
// faces along paths"; ISM's paths live on refined edges so that crossing, disjointness
// and cyclic order become combinatorial facts of one halfedge structure).
//
// Every refined vertex keeps its place on the ORIGINAL mesh (vertex, original halfedge
// + t, or original face + weights: doubles, each the exact interpolation rounded once)
// and every refined face the index of the original face containing it. The refinement
// is a subdivision of each original face exactly when every refined face is positively
// oriented in the barycentric coordinates of its original face. The inserter keeps that
// true by exact tests on the rounded places (a split whose rounded point folds a face,
// and a flip that would, are refused); validation/partition_certificate checks it again
// independently. Refined positions are position_3 of the place.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "algorithms/geodesic/shortest_path.h"
#include "kernel/mesh.h"
#include "kernel/surface_point.h"

namespace ism {

struct RefinedMesh {
  Mesh mesh;
  std::vector<SurfacePoint> place;           // by refined vertex, on the original mesh
  std::vector<std::uint32_t> face_original;  // by refined face
  std::vector<std::uint32_t> face_stamp;     // by refined face: version of its last change
};

// The unrefined copy: place = the vertex itself, face_original = the face itself.
RefinedMesh make_refined_mesh(const Mesh& original);

struct InsertedPath {
  bool ok = false;
  std::vector<Vertex_index> vertices;    // refined vertices, source to target
  std::vector<Halfedge_index> halfedges; // vertices[i] -> vertices[i+1]
  std::string failure;
};

// Splits the edges at the path's Steiner points (each split edge's faces are cut to the
// opposite corners), then makes every segment an edge: a segment through a face is
// recovered by exact edge flips inside the piece of that face (Sloan's edge recovery,
// orientation in the original face's barycentric coordinates). Faces changed get
// `stamp`. Fails (ok = false, the mesh may be partly refined: call it on a copy) when
// a segment cannot be recovered, e.g. for a path crossing itself inside one face, or
// when a rounded split point would fold a face around it.
// \pre the path was traced on r.mesh in its current state; `original` is r's original.
InsertedPath insert_path(RefinedMesh& r, const Mesh& original, const TracedPath& path, std::uint32_t stamp);

// The place of the point at parameter t on the refined segment a -> b on the original
// mesh: the exact interpolation of the ends' places, rounded once per coordinate (on an
// original edge it stays on that edge). `face_hint` is the original face holding the
// segment when it does not lie on an original edge.
SurfacePoint interpolate_place(const SurfacePoint& a, const SurfacePoint& b, double t, Face_index face_hint,
                               const Mesh& original);

}  // namespace ism
