// Exact certificates of planar disk embeddings and spherical embeddings.
//
// Independent of the code that builds embeddings: only the kernel's exact predicates
// and mesh queries are used, on exactly the double coordinates given.
//
// A disk embedding (one boundary loop) is certified when
//  1. every triangle is strictly counterclockwise (orientation_2 positive);
//  2. the boundary loop, in counterclockwise loop order (kernel/boundary_loops.h),
//     is a simple polygon and is counterclockwise;
//  3. every interior vertex's 1-ring turns exactly once around it (winding number 1,
//     computed exactly from half-open quadrants and orientation tests).
// Together these imply that the piecewise linear map is a bijection onto the
// polygon's interior.
//
// A sphere embedding (closed mesh) is certified when every face is positively
// oriented as a spherical triangle (sgn det[u_a, u_b, u_c] > 0, i.e. counterclockwise
// seen from outside) and the covering degree is one: a generic direction lies in
// exactly one face's cone (signed count). Positive faces of a degree-one covering
// form a homeomorphism onto the sphere. The triangles are the central projections
// of the given points, so scaling a point never changes the verdict.
//
// A flat torus chart (kernel/torus_chart.h) of a closed mesh is certified when
//  1. its lattice shifts are consistent: shift[opposite(h)] = -shift[h], and they sum
//     to zero around every face, so the chart is a continuous map onto R^2 / Z^2;
//  2. every face, lifted, is strictly counterclockwise (exact);
//  3. the lifted faces' areas sum exactly to 1, the area of the unit square.
// By 1 and 2 the map is a branched covering of the torus whose degree is the total
// lifted area (the signed area sum always equals the degree once the shifts are
// consistent); by 3 that degree is one, and a degree-one branched covering has no
// branch point (each has local degree at least 2): a homeomorphism. (Riemann-Hurwitz,
// chi(M) = d chi(T) - branching = 0, says the same for genus 1; other closed meshes
// cannot pass.)
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "kernel/kernels.h"
#include "kernel/mesh.h"
#include "kernel/torus_chart.h"

namespace ism {

struct EmbeddingCertificate {
  bool valid = false;
  std::size_t faces = 0;
  std::size_t flipped = 0;     // strictly negative faces
  std::size_t degenerate = 0;  // zero-area faces (collinear, or coplanar with the centre)
  // Disk: the smallest signed area, exact then rounded. Sphere: the smallest
  // det[u_a, u_b, u_c] / 6 (signed volume of the cone with the centre), likewise.
  double min_signed_area = 0;
  std::optional<std::size_t> worst_face;  // where that minimum is attained
  // Disk only.
  bool boundary_simple = false;
  bool boundary_counterclockwise = false;
  std::size_t winding_violations = 0;  // interior vertices whose ring does not turn exactly once
  std::optional<std::size_t> first_winding_violation;
  // Sphere and torus (for the torus: the exact total area when it is an integer).
  long long covering_degree = 0;
  // The first failed check with its witness, empty when valid.
  std::string failure;
};

// \pre uv.size() == mesh.number_of_vertices(); the mesh has exactly one boundary loop
//      (otherwise the certificate fails with that reason).
EmbeddingCertificate certify_disk_embedding(const Mesh& mesh, const std::vector<Point_2>& uv);

// \pre xyz.size() == mesh.number_of_vertices(); the mesh is closed (otherwise the
//      certificate fails with that reason).
EmbeddingCertificate certify_sphere_embedding(const Mesh& mesh, const std::vector<Point_3>& xyz);

// \pre the chart has one uv per vertex and one shift per halfedge (otherwise the
//      certificate fails with that reason).
EmbeddingCertificate certify_torus_embedding(const Mesh& mesh, const TorusChart& chart);

}  // namespace ism
