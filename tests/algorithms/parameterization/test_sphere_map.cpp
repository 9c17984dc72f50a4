// Sphere maps: exact star-shapedness, each method, inward-facing meshes, and the
// rule that no uncertified map is ever reported as valid.
#include <catch2/catch.hpp>

#include "algorithms/parameterization/sphere_map.h"
#include "algorithms/parameterization/star_point.h"
#include "kernel/error.h"
#include "kernel/io/read_mesh.h"
#include "tests/manifest.h"
#include "tests/test_paths.h"
#include "validation/embedding_certificate.h"

namespace {

using ism::SphereMethod;

ism::Mesh shared(const std::string& file) { return ism::read_mesh(ism::test::shared_mesh(file)); }

ism::SphereMap sphere_map(const ism::Mesh& mesh, SphereMethod method) {
  ism::SphereMapOptions o;
  o.method = method;
  return ism::map_to_sphere(mesh, o);
}

// A stellated octahedron: every face of an octahedron gets an apex pushed outwards.
// Not convex, but star-shaped around the origin.
ism::Mesh stellated_octahedron(double apex) {
  ism::Mesh mesh;
  const ism::Vertex_index px = mesh.add_vertex({1, 0, 0}), nx = mesh.add_vertex({-1, 0, 0});
  const ism::Vertex_index py = mesh.add_vertex({0, 1, 0}), ny = mesh.add_vertex({0, -1, 0});
  const ism::Vertex_index pz = mesh.add_vertex({0, 0, 1}), nz = mesh.add_vertex({0, 0, -1});
  const std::array<std::array<ism::Vertex_index, 3>, 8> faces{{{px, py, pz}, {py, nx, pz}, {nx, ny, pz}, {ny, px, pz},
                                                                {py, px, nz}, {nx, py, nz}, {ny, nx, nz}, {px, ny, nz}}};
  for (const auto& f : faces) {
    const ism::Point_3 &a = mesh.point(f[0]), &b = mesh.point(f[1]), &c = mesh.point(f[2]);
    const ism::Vertex_index top = mesh.add_vertex(ism::Point_3(apex * (a.x() + b.x() + c.x()),
                                                               apex * (a.y() + b.y() + c.y()),
                                                               apex * (a.z() + b.z() + c.z())));
    mesh.add_face(f[0], f[1], top);
    mesh.add_face(f[1], f[2], top);
    mesh.add_face(f[2], f[0], top);
  }
  return mesh;
}

ism::Mesh reversed(const ism::Mesh& mesh) {
  ism::Mesh out;
  for (ism::Vertex_index v : mesh.vertices()) out.add_vertex(mesh.point(v));
  for (ism::Face_index f : mesh.faces()) {
    const auto c = ism::face_corners(f, mesh);
    out.add_face(c[0], c[2], c[1]);
  }
  return out;
}

}  // namespace

TEST_CASE("star-shapedness is decided exactly", "[algorithms][sphere]") {
  CHECK(ism::find_star_point(shared("cgal/sphere.off")).star_shaped);
  CHECK(ism::find_star_point(shared("cgal/ellipsoid.off")).star_shaped);
  const ism::StarPointResult spiky = ism::find_star_point(stellated_octahedron(2.0));
  CHECK(spiky.star_shaped);
  REQUIRE(spiky.point);
  CHECK(ism::is_star_point(stellated_octahedron(2.0), *spiky.point));
  CHECK_FALSE(ism::find_star_point(shared("libigl-tutorial-data/decimated-knight.off")).star_shaped);
  CHECK_FALSE(ism::find_star_point(shared("cgal/cactus.off")).star_shaped);
}

TEST_CASE("central projection of star-shaped meshes is certified", "[algorithms][sphere]") {
  for (const ism::Mesh& mesh : {shared("cgal/sphere.off"), shared("cgal/ellipsoid.off"), stellated_octahedron(2.0)}) {
    const ism::SphereMap map = sphere_map(mesh, SphereMethod::central);
    CHECK(map.method_used == SphereMethod::central);
    const ism::EmbeddingCertificate c = ism::certify_sphere_embedding(mesh, map.xyz);
    CHECK(c.valid);
    CHECK(c.covering_degree == 1);
    for (const ism::Point_3& p : map.xyz) CHECK(std::abs(p.x() * p.x() + p.y() * p.y() + p.z() * p.z() - 1) < 1e-15);
  }
}

TEST_CASE("the Tutte lift certifies where projection and relaxation fail", "[algorithms][sphere][shared]") {
  for (const char* file : {"libigl-tutorial-data/decimated-knight.off", "cgal/cactus.off", "cgal/cow.off",
                           "libigl-tutorial-data/bunny.off", "surface-maps-via-adaptive-triangulations/shrec/398.off"}) {
    INFO(file);
    const ism::Mesh mesh = shared(file);
    const ism::SphereMap map = sphere_map(mesh, SphereMethod::tutte_lift);
    const ism::EmbeddingCertificate c = ism::certify_sphere_embedding(mesh, map.xyz);
    CHECK(c.valid);
    CHECK(map.locally_injective);
    // Automatic mode ends certified too, with the reasons for each step recorded.
    const ism::SphereMap automatic = sphere_map(mesh, SphereMethod::automatic);
    CHECK(ism::certify_sphere_embedding(mesh, automatic.xyz).valid);
    CHECK_FALSE(automatic.fallbacks.empty());
  }
}

TEST_CASE("simplification certifies a sphere map of every shared closed genus-0 mesh",
          "[algorithms][sphere][shared]") {
  std::size_t meshes = 0;
  for (const ism::test::ManifestRow& row : ism::test::read_manifest()) {
    if (!row.is_closed_genus_0()) continue;
    ++meshes;
    INFO(row.file);
    const ism::Mesh mesh = shared(row.file);
    ism::SphereMapOptions o;
    o.method = SphereMethod::simplification;
    o.allow_fallback = false;
    const ism::SphereMap map = ism::map_to_sphere(mesh, o);
    const ism::EmbeddingCertificate c = ism::certify_sphere_embedding(mesh, map.xyz);
    INFO(c.failure << (map.fallbacks.empty() ? "" : map.fallbacks.front()));
    CHECK(c.valid);
    CHECK(c.covering_degree == 1);
    CHECK(map.method_used == SphereMethod::simplification);
  }
  CHECK(meshes >= 40);
}

TEST_CASE("inward-facing meshes get positive sphere maps", "[algorithms][sphere]") {
  const ism::Mesh inward = reversed(shared("cgal/sphere.off"));
  REQUIRE(ism::volume_sign(inward) < 0);
  for (SphereMethod m : {SphereMethod::central, SphereMethod::relaxation, SphereMethod::simplification,
                         SphereMethod::tutte_lift}) {
    INFO(ism::to_string(m));
    CHECK(ism::certify_sphere_embedding(inward, sphere_map(inward, m).xyz).valid);
  }
}

TEST_CASE("a sphere map is only called injective when the certificate agrees", "[algorithms][sphere][shared]") {
  // Small closed genus-0 meshes of the manifest, every method without fallback.
  for (const ism::test::ManifestRow& row : ism::test::read_manifest()) {
    if (!row.is_closed_genus_0() || row.faces > 6000) continue;
    const ism::Mesh mesh = shared(row.file);
    for (SphereMethod m : {SphereMethod::central, SphereMethod::relaxation, SphereMethod::simplification,
                           SphereMethod::tutte_lift}) {
      INFO(row.file << " " << ism::to_string(m));
      ism::SphereMapOptions o;
      o.method = m;
      o.allow_fallback = false;
      const ism::SphereMap map = ism::map_to_sphere(mesh, o);
      CHECK(map.locally_injective == ism::certify_sphere_embedding(mesh, map.xyz).valid);
    }
  }
}

TEST_CASE("sphere maps need closed genus-0 meshes", "[algorithms][sphere][shared]") {
  CHECK_THROWS_AS(ism::map_to_sphere(shared("cgal/nefertiti.off")), ism::PreconditionError);
  CHECK_THROWS_AS(ism::map_to_sphere(shared("cgal/pipe.off")), ism::PreconditionError);
}
