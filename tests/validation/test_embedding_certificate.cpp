// The embedding certificates reject every kind of broken map, name what failed, and
// accept valid maps however thin their triangles are.
#include <catch2/catch.hpp>

#include <cmath>

#include "algorithms/parameterization/disk_map.h"
#include "algorithms/parameterization/sphere_map.h"
#include "kernel/io/read_mesh.h"
#include "tests/mesh_builders.h"
#include "tests/test_paths.h"
#include "validation/embedding_certificate.h"

namespace {

std::vector<ism::Point_2> tutte_of(const ism::Mesh& mesh) {
  ism::DiskMapOptions o;
  o.method = ism::DiskMethod::tutte;
  return ism::map_to_disk(mesh, o).uv;
}

// A centre vertex with a ring of six whose image turns twice around the centre: every
// triangle is positive, but the ring (and boundary) winds twice.
ism::Mesh six_fan() {
  ism::Mesh mesh;
  const ism::Vertex_index centre = mesh.add_vertex({0, 0, 0});
  std::vector<ism::Vertex_index> ring;
  for (int k = 0; k < 6; ++k) {
    const double a = 2 * 3.14159265358979323846 * k / 6;
    ring.push_back(mesh.add_vertex({std::cos(a), std::sin(a), 0}));
  }
  for (int k = 0; k < 6; ++k) mesh.add_face(centre, ring[k], ring[(k + 1) % 6]);
  return mesh;
}

}  // namespace

TEST_CASE("a ring that turns twice is caught", "[validation][certificate]") {
  const ism::Mesh mesh = six_fan();
  std::vector<ism::Point_2> uv(7);
  uv[0] = ism::Point_2(0, 0);
  for (int k = 0; k < 6; ++k) {
    const double a = 4 * 3.14159265358979323846 * k / 6;  // two turns in six steps of 120 degrees
    const double r = 1 + 0.1 * k;
    uv[k + 1] = ism::Point_2(r * std::cos(a), r * std::sin(a));
  }
  const ism::EmbeddingCertificate c = ism::certify_disk_embedding(mesh, uv);
  CHECK(c.flipped == 0);
  CHECK(c.degenerate == 0);
  CHECK_FALSE(c.boundary_simple);
  CHECK(c.winding_violations == 1);
  CHECK(c.first_winding_violation == 0u);
  CHECK_FALSE(c.valid);
  // The same fan laid out once around is valid.
  for (int k = 0; k < 6; ++k) {
    const double a = 2 * 3.14159265358979323846 * k / 6;
    uv[k + 1] = ism::Point_2(std::cos(a), std::sin(a));
  }
  CHECK(ism::certify_disk_embedding(mesh, uv).valid);
}

TEST_CASE("flipped, degenerate and mirrored disk maps are rejected", "[validation][certificate]") {
  const ism::Mesh mesh = ism::test::grid(6);
  const std::vector<ism::Point_2> good = tutte_of(mesh);
  REQUIRE(ism::certify_disk_embedding(mesh, good).valid);
  const ism::Vertex_index v(3 * 7 + 3);  // an interior vertex
  const ism::Halfedge_index h = ism::outgoing_halfedges_ccw(mesh, v).front();
  const ism::Vertex_index u = mesh.target(h);
  const auto beyond = [](const ism::Point_2& from, const ism::Point_2& over) {
    return ism::Point_2(over.x() + 0.5 * (over.x() - from.x()), over.y() + 0.5 * (over.y() - from.y()));
  };

  std::vector<ism::Point_2> pushed = good;  // across its neighbour u
  pushed[v.idx()] = beyond(good[v.idx()], good[u.idx()]);
  ism::EmbeddingCertificate c = ism::certify_disk_embedding(mesh, pushed);
  CHECK_FALSE(c.valid);
  CHECK(c.flipped > 0);
  CHECK_THAT(c.failure, Catch::Contains("is flipped"));

  std::vector<ism::Point_2> coincident = good;  // onto its neighbour: two faces collapse
  coincident[v.idx()] = good[u.idx()];
  c = ism::certify_disk_embedding(mesh, coincident);
  CHECK_FALSE(c.valid);
  CHECK(c.degenerate == 2);
  CHECK_THAT(c.failure, Catch::Contains("is degenerate"));

  std::vector<ism::Point_2> mirrored = good;
  for (ism::Point_2& p : mirrored) p = ism::Point_2(-p.x(), p.y());
  c = ism::certify_disk_embedding(mesh, mirrored);
  CHECK_FALSE(c.valid);
  CHECK(c.flipped == mesh.number_of_faces());
  CHECK(c.boundary_simple);
  CHECK_FALSE(c.boundary_counterclockwise);
}

TEST_CASE("near-degenerate but valid maps certify exactly", "[validation][certificate]") {
  // A fan whose triangles have areas near 1e-30: far below any tolerance, still valid.
  const ism::Mesh mesh = six_fan();
  std::vector<ism::Point_2> uv(7);
  uv[0] = ism::Point_2(0.5, 0.5);
  for (int k = 0; k < 6; ++k) {
    const double a = 2 * 3.14159265358979323846 * k / 6;
    uv[k + 1] = ism::Point_2(0.5 + 1e-15 * std::cos(a), 0.5 + 1e-15 * std::sin(a));
  }
  const ism::EmbeddingCertificate c = ism::certify_disk_embedding(mesh, uv);
  INFO(c.failure);
  CHECK(c.valid);
  CHECK(c.min_signed_area > 0);
  CHECK(c.min_signed_area < 1e-29);
  // One unit in the last place moves the centre onto a ring edge's line: degenerate.
  std::vector<ism::Point_2> bad = uv;
  bad[0] = ism::Point_2(uv[1].x(), uv[1].y());
  CHECK_FALSE(ism::certify_disk_embedding(mesh, bad).valid);
}

TEST_CASE("broken sphere maps are rejected", "[validation][certificate][shared]") {
  const ism::Mesh mesh = ism::read_mesh(ism::test::shared_mesh("cgal/sphere.off"));
  const std::vector<ism::Point_3> good = ism::map_to_sphere(mesh).xyz;
  const ism::EmbeddingCertificate ok = ism::certify_sphere_embedding(mesh, good);
  REQUIRE(ok.valid);
  CHECK(ok.covering_degree == 1);

  std::vector<ism::Point_3> antipodal = good;
  for (ism::Point_3& p : antipodal) p = ism::Point_3(-p.x(), -p.y(), -p.z());
  ism::EmbeddingCertificate c = ism::certify_sphere_embedding(mesh, antipodal);
  CHECK_FALSE(c.valid);
  CHECK(c.flipped == mesh.number_of_faces());

  std::vector<ism::Point_3> swapped = good;
  std::swap(swapped[0], swapped[100]);
  c = ism::certify_sphere_embedding(mesh, swapped);
  CHECK_FALSE(c.valid);
  CHECK(c.flipped > 0);

  // Scaling a point keeps its ray, hence the certificate.
  std::vector<ism::Point_3> scaled = good;
  scaled[5] = ism::Point_3(3 * good[5].x(), 3 * good[5].y(), 3 * good[5].z());
  CHECK(ism::certify_sphere_embedding(mesh, scaled).valid);
}
