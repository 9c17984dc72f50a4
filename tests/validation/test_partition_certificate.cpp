// The partition certificate accepts a certified partition and names the check that a
// corrupted one breaks.
#include <catch2/catch.hpp>

#include <algorithm>

#include "algorithms/partition/consistent_partition.h"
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
