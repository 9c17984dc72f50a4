// From an exact overlay (algorithms/overlay/overlay.h) to an InterSurfaceMap on the
// original meshes: every node's exact place on each tessellated mesh, carried to the
// original mesh when the tessellated mesh is a refinement of it (boundary merging,
// partition tiles), then rounded once by MapBuilder.
#pragma once

#include <vector>

#include "algorithms/map/map_builder.h"
#include "kernel/mesh.h"
#include "kernel/mutual_tessellation.h"
#include "kernel/surface_point.h"

namespace ism {

// Exact place of a surface point of an original mesh (the doubles of the point taken
// exactly; face weights normalized exactly).
ExactSurfacePoint::InFace exact_place(const SurfacePoint& point, const Mesh& mesh);

// How a tessellated mesh sits in an original mesh: each of its vertices as an exact
// place of the original, and each of its faces inside one original face. The identity
// refinement of a mesh is `identity_refinement(mesh)`: it lists no vertex places (a
// vertex is itself, its place read off the mesh when needed, so the common case of
// a whole-mesh overlay builds no rationals per vertex).
struct Refinement {
  std::vector<ExactSurfacePoint::InFace> vertex_place;  // per tessellated vertex; empty when identity
  std::vector<std::uint32_t> face_original;  // per tessellated face
  bool identity = false;
};

Refinement identity_refinement(const Mesh& mesh);

enum class OverlayDomain { planar, sphere };

// Adds the overlay's nodes and cells to `builder`. `mesh_a`, `mesh_b` are the meshes
// the overlay was computed on (uv or sphere positions in `m`), `refine_a`, `refine_b`
// how they sit in the builder's original meshes; every cell gets `tag`. Returns the builder index of every
// overlay node. `filtered` (planar overlays): round nodes through the error-bounded
// filter (rounded_canonical_place) before the exact path; off only to compare the two,
// which give the same map.
std::vector<std::uint32_t> add_overlay(MapBuilder& builder, const MutualTessellation& m, OverlayDomain domain,
                                       const Mesh& mesh_a, const Refinement& refine_a, const Mesh& mesh_b,
                                       const Refinement& refine_b, std::uint32_t tag = 0, bool filtered = true);

// The map of an overlay of two whole meshes, planar or on the sphere (Alexa 2002,
// section 4.4): add_overlay with identity refinements. `node_of`, when given, gets the
// map node of every tessellation node.
InterSurfaceMap map_from_overlay(const MutualTessellation& m, OverlayDomain domain, const Mesh& mesh_a,
                                 const Mesh& mesh_b, std::string options_json, std::size_t* centroid_splits = nullptr,
                                 std::vector<std::uint32_t>* node_of = nullptr);

}  // namespace ism
