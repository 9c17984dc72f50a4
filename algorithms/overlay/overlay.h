// The exact overlay of two triangulations embedded in one convex domain, or of two
// sphere maps: their mutual tessellation (kernel/mutual_tessellation.h). Kanai et al.
// 2000, "Combining two embeddings"; Alexa 2002, section 4.4.1.
//
// Every vertex of A is located in B (and vice versa) and every edge of A is traced
// through B (and vice versa) by segment_trace.h, starting from the location of one
// endpoint, so the work is proportional to the sizes of both meshes plus the number of
// crossings. Coincident vertices, vertices on edges and collinear overlapping edges
// are found by exact predicates and become shared nodes and shared edges. The
// refinement's faces are then traced around its nodes, whose edges are ordered
// counterclockwise: at a crossing by the side the trace recorded, at a vertex inside a
// face of the other mesh by its mesh's rotation (a valid embedding keeps it), and
// elsewhere by exact comparisons of their directions (taken from the original edges'
// endpoints, never from constructed points).
#pragma once

#include <vector>

#include "kernel/kernels.h"
#include "kernel/mesh.h"
#include "kernel/mutual_tessellation.h"

namespace ism {

struct PlanarEmbedding {
  const Mesh& mesh;
  const std::vector<Point_2>& uv;  // per vertex
};

struct SphereEmbedding {
  const Mesh& mesh;
  const std::vector<Point_3>& xyz;  // per vertex: its ray from the centre
};

// \pre both embeddings are valid (every face strictly counterclockwise) and cover the
//      same convex domain exactly: each boundary vertex of one lies on the other's
//      boundary (true for two maps onto the unit square, whose sides are exact);
// \throw PreconditionError when an edge of one leaves the other's domain.
MutualTessellation overlay_planar(const PlanarEmbedding& a, const PlanarEmbedding& b);

// The same on the sphere (Alexa 2002, section 4.4: great arcs, the same traversal):
// edges are minor great arcs, every predicate is a sign of det[u, v, w] on the given
// doubles. Nodes around a vertex are ordered by those signs; the four pieces at a
// crossing by which side of one arc the other arc's end lies. Every face is a cell.
// \pre both embeddings are valid sphere maps (certify_sphere_embedding).
MutualTessellation overlay_sphere(const SphereEmbedding& a, const SphereEmbedding& b);

}  // namespace ism
