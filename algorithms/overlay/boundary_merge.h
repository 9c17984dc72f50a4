// Merging the boundaries of two disk embeddings (Alexa 2002, section 4.3) so that
// they can be overlaid: each mesh's boundary vertices are inserted into the other's
// boundary edges, so that both boundaries pass through the same points in the same
// order and cover exactly the same domain.
//
// Boundary points are ordered by exact angle around a centre that both domains see
// their whole boundary from (convex domains: the average of A's boundary points,
// checked exactly). A point of B between consecutive boundary vertices a_i, a_i+1 of A
// becomes a new vertex of A on its boundary edge a_i -> a_i+1, at B's exact uv; the
// edge's face (a_i, a_i+1, x) is split into a fan from x. On A's surface the new
// vertex is the point of the edge a_i a_i+1 at the parameter of its projection onto
// the chord. Every refined triangle is checked to be strictly positive (exactly); a
// point so far inside a chord that a fan triangle flips is refused.
#pragma once

#include <vector>

#include "algorithms/overlay/overlay.h"
#include "kernel/mesh.h"

namespace ism {

struct BoundaryMergedPair {
  Mesh mesh_a, mesh_b;  // the originals' vertices first, in order; inserted vertices after
  std::vector<Point_2> uv_a, uv_b;
  std::size_t inserted_into_a = 0, inserted_into_b = 0;
};

// \pre a and b are certified disk embeddings of convex domains that agree up to
//      rounding; \throw PreconditionError when a refined embedding does not certify.
BoundaryMergedPair merge_boundaries(const PlanarEmbedding& a, const PlanarEmbedding& b);

}  // namespace ism
