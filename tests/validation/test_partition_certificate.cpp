// The partition certificate accepts a certified partition and names the check that a
// corrupted one breaks.
#include <catch2/catch.hpp>

#include <algorithm>

#include "algorithms/partition/consistent_partition.h"
#include "kernel/face_barycentric.h"
#include "tests/test_paths.h"
#include "validation/partition_certificate.h"

namespace ism {

TEST_CASE("the partition certificate names the broken check", "[partition]") {
  const Mesh a = read_mesh(test::shared_mesh("cgal/sphere.off"));
  const Mesh b = read_mesh(test::shared_mesh("cgal/ellipsoid.off"));
  const MeshPartition good = partition_consistently(a, b, {{0, 0}, {19, 19}, {38, 38}, {57, 57}, {76, 76}, {95, 95}});
  const PartitionCertificate ok = certify_partition(good, a, b);
  INFO(ok.failure);
  REQUIRE(ok.legal);
  CHECK(ok.failed_check.empty());
  CHECK(ok.faces_checked == good.side[0].refined.number_of_faces() + good.side[1].refined.number_of_faces());
  CHECK(ok.patches_checked == 2 * good.patches.size());

  SECTION("a patch's sides out of order") {
    MeshPartition p = good;
    std::swap(p.patches[0].sides[0], p.patches[0].sides[1]);
    CHECK(certify_partition(p, a, b).failed_check == "patch_sides");
  }
  SECTION("two paths sharing a vertex") {
    MeshPartition p = good;
    // Path 1 gets a detour through an interior vertex of path 0 on A.
    auto& p0 = p.side[0].path_vertices[0];
    auto& p1 = p.side[0].path_vertices[1];
    REQUIRE(p0.size() > 2);
    p1.insert(p1.begin() + 1, p0[1]);
    const PartitionCertificate c = certify_partition(p, a, b);
    CHECK((c.failed_check == "paths_disjoint" || c.failed_check == "paths_simple"));
    // Make it exact: with the edge present, the shared vertex is what fails.
    MeshPartition q = good;
    auto& r0 = q.side[0].path_vertices[0];
    auto& r1 = q.side[0].path_vertices[1];
    bool done = false;
    for (std::size_t k = 1; k + 1 < r1.size() && !done; ++k) {
      for (std::size_t m = 1; m + 1 < r0.size() && !done; ++m) {
        if (CGAL::halfedge(Vertex_index(r1[k - 1]), Vertex_index(r0[m]), q.side[0].refined).second &&
            CGAL::halfedge(Vertex_index(r0[m]), Vertex_index(r1[k + 1]), q.side[0].refined).second) {
          r1[k] = r0[m];
          done = true;
        }
      }
    }
    if (done) CHECK(certify_partition(q, a, b).failed_check == "paths_disjoint");
  }
  SECTION("a path reversed on one mesh") {
    MeshPartition p = good;
    std::reverse(p.side[1].path_vertices[2].begin(), p.side[1].path_vertices[2].end());
    const PartitionCertificate c = certify_partition(p, a, b);
    CHECK(c.failed_check == "path_endpoints");
    CHECK(c.failure_side == 1);
    CHECK(c.failure_index == 2);
  }
  SECTION("a refined vertex moved out of its face") {
    MeshPartition p = good;
    const Vertex_index v(static_cast<std::uint32_t>(p.side[0].refined.number_of_vertices() - 1));
    p.side[0].vertex_on_original[v.idx()] = SurfacePoint::on_vertex(Vertex_index(161));
    CHECK(certify_partition(p, a, b).failed_check == "refinement");
  }
  SECTION("a patch label changed") {
    MeshPartition p = good;
    p.side[1].face_patch[0] = (p.side[1].face_patch[0] + 1) % static_cast<int>(p.patches.size());
    CHECK(certify_partition(p, a, b).failed_check == "patch_disk");
  }
}

}  // namespace ism

namespace ism {

// Three corners of a thin refined face in one original triangle: edge points on its
// sides 0 -> 1 (t) and 0 -> 2 (s), and a face point within an ulp of the segment
// between them. Exactly, the face is positive; with 1 - t and 1 - s rounded to doubles
// (what kernel/face_barycentric, shared with the refiner, computes) it is negative. The
// certificate evaluates the places as the map does, exactly (issue 11, item 4).
TEST_CASE("the refinement check evaluates places exactly, not through the refiner's doubles", "[validation][partition]") {
  TriangleSoup soup;
  soup.points = {Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0, 1, 0)};
  soup.triangles = {{0, 1, 2}};
  const Mesh mesh = build_mesh(soup);
  const Face_index f(0);
  REQUIRE(face_corners(f, mesh)[0] == Vertex_index(0));
  REQUIRE(face_corners(f, mesh)[1] == Vertex_index(1));
  const double t = 0.30340086682041895, s = 0.29060200855600155;
  const std::array<SurfacePoint, 3> corners{
      SurfacePoint::on_edge(CGAL::halfedge(Vertex_index(0), Vertex_index(1), mesh).first, t),
      SurfacePoint::on_edge(CGAL::halfedge(Vertex_index(0), Vertex_index(2), mesh).first, s),
      SurfacePoint::in_face(f, 0.6986262530874839, 0.255347366695605, 0.04602638021691109)};
  CHECK(refined_face_orientation(corners, f, mesh) == Orientation::positive);
  // The doubles' answer, for the record.
  Point_3 w[3];
  for (int k = 0; k < 3; ++k) w[k] = *barycentric_in_face(corners[k], f, mesh);
  CHECK(orientation_3_origin(w[0], w[1], w[2]) == Orientation::negative);
  // A corner off the face is no answer.
  const std::array<SurfacePoint, 3> off{corners[0], corners[1], SurfacePoint::in_face(Face_index(1), 1, 1, 1)};
  CHECK_FALSE(refined_face_orientation(off, f, mesh).has_value());
}

}  // namespace ism
