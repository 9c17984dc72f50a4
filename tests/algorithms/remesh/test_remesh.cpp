// Semi-regular remeshing and geometry images: the right connectivity (genus, valence,
// counts), the input's shape within a measured Hausdorff distance, and the base domains
// themselves checked exactly.
#include <catch2/catch.hpp>

#include <map>

#include "algorithms/pipeline/base_domain_map.h"
#include "algorithms/remesh/geometry_image.h"
#include "algorithms/remesh/semiregular_remesh.h"
#include "algorithms/remesh/surface_distance.h"
#include "kernel/error.h"
#include "kernel/predicates.h"
#include "kernel/topology.h"
#include "tests/mesh_builders.h"
#include "tests/test_paths.h"

namespace {

// Topology of a polygon surface, through the soup analysis every input goes through.
ism::TopologyReport topology_of(const std::vector<ism::Point_3>& points, const std::vector<std::vector<ism::Index>>& faces) {
  ism::TriangleSoup soup;
  soup.points = points;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    for (std::size_t k = 1; k + 1 < faces[f].size(); ++k) {
      soup.triangles.push_back({faces[f][0], faces[f][k], faces[f][k + 1]});
      soup.source_face.push_back(static_cast<ism::Index>(f));
    }
  }
  soup.file_faces = faces.size();
  return ism::analyze_topology(soup);
}

std::map<std::size_t, std::size_t> valence_histogram(std::size_t vertices, const std::vector<std::vector<ism::Index>>& faces) {
  std::vector<std::size_t> valence(vertices, 0);
  for (const auto& f : faces)
    for (const ism::Index v : f) ++valence[v];  // faces per vertex = valence on a closed surface
  std::map<std::size_t, std::size_t> histogram;
  for (const std::size_t k : valence) ++histogram[k];
  return histogram;
}

std::vector<std::vector<ism::Index>> as_faces(const std::vector<ism::Triangle>& triangles) {
  std::vector<std::vector<ism::Index>> faces;
  for (const ism::Triangle& t : triangles) faces.push_back({t[0], t[1], t[2]});
  return faces;
}

double hausdorff_percent(const ism::Mesh& mesh, const std::vector<ism::Point_3>& points,
                         const std::vector<std::vector<ism::Index>>& faces) {
  const double d = ism::bounding_box_diagonal(mesh);
  return 100 * ism::symmetric_hausdorff_distance(mesh, points, faces, d / 300) / d;
}

}  // namespace

TEST_CASE("the base polyhedra are positive around the origin and subdivide regularly", "[remesh]") {
  for (const ism::BaseDomain domain : {ism::BaseDomain::tetrahedron, ism::BaseDomain::octahedron}) {
    const ism::PolyhedronDomain d = ism::subdivide(ism::base_polyhedron(domain), 3);
    for (const ism::Triangle& t : d.triangles)
      REQUIRE(ism::orientation_3_origin(d.points[t[0]], d.points[t[1]], d.points[t[2]]) == ism::Orientation::positive);
    const ism::TopologyReport top = topology_of(d.points, as_faces(d.triangles));
    CHECK(top.manifold());
    CHECK(top.genus() == 0);
    const std::size_t corners = domain == ism::BaseDomain::tetrahedron ? 4 : 6;
    CHECK(d.triangles.size() == (domain == ism::BaseDomain::tetrahedron ? 4u : 8u) * 64);
    const auto histogram = valence_histogram(d.points.size(), as_faces(d.triangles));
    CHECK(histogram.at(domain == ism::BaseDomain::tetrahedron ? 3 : 4) == corners);
    CHECK(histogram.at(6) == d.points.size() - corners);
  }
}

TEST_CASE("toroidal geometry image of bob: a valence-4 genus-1 surface near the input", "[remesh][torus]") {
  const ism::Mesh bob = ism::read_mesh(ism::test::shared_mesh("HomologyInference/bob_tri.obj"));
  const ism::BaseDomainMap map = ism::certified_base_domain_map(bob, ism::BaseDomain::torus);
  REQUIRE(map.certificate.valid);
  CHECK_THROWS_AS(ism::toroidal_geometry_image(bob, map.torus, 3), ism::PreconditionError);
  const ism::GeometryImage image = ism::toroidal_geometry_image(bob, map.torus, 257);
  REQUIRE(image.pixels.size() == 257u * 257u);
  // Periodic: the last row and column repeat the first, bit for bit.
  for (std::size_t k = 0; k < 257; ++k) {
    REQUIRE(image.pixels[k * 257 + 256] == image.pixels[k * 257]);
    REQUIRE(image.pixels[256 * 257 + k] == image.pixels[k]);
  }
  const ism::ImageSurface s = ism::image_surface(image);
  CHECK(s.points.size() == 256u * 256u);
  const ism::TopologyReport top = topology_of(s.points, s.faces);
  CHECK(top.manifold());
  CHECK(top.consistently_oriented());
  CHECK(top.genus() == 1);
  CHECK(valence_histogram(s.points.size(), s.faces) == std::map<std::size_t, std::size_t>{{4, 256u * 256u}});
  // docs/remesh.md: the documented bound at N = 257.
  CHECK(hausdorff_percent(bob, s.points, s.faces) < 1.0);
}

TEST_CASE("octahedral geometry image of a genus-0 mesh: the octahedron's pattern, welded", "[remesh][sphere]") {
  const ism::Mesh spot = ism::read_mesh(ism::test::shared_mesh("surface-maps-via-adaptive-triangulations/spot/spot.obj"));
  // Shapiro and Tal's embedding, then its stretch optimized (docs/remesh.md).
  ism::BaseDomainMapOptions options;
  options.sphere.method = ism::SphereMethod::simplification;
  const ism::BaseDomainMap map = ism::certified_base_domain_map(spot, ism::BaseDomain::octahedron, options);
  REQUIRE(map.certificate.valid);
  CHECK(map.method.find("stretch optimized") != std::string::npos);
  const std::size_t n = 257;
  const ism::GeometryImage image = ism::octahedral_geometry_image(spot, map.sphere_xyz, n);
  // The unfolding glues the border to itself: (u, 1) is (-u, 1), likewise on each side.
  for (std::size_t k = 0; k < n; ++k) {
    REQUIRE(image.pixels[(n - 1) * n + k] == image.pixels[(n - 1) * n + (n - 1 - k)]);
    REQUIRE(image.pixels[k] == image.pixels[n - 1 - k]);
    REQUIRE(image.pixels[k * n] == image.pixels[(n - 1 - k) * n]);
    REQUIRE(image.pixels[k * n + n - 1] == image.pixels[(n - 1 - k) * n + n - 1]);
  }
  const ism::ImageSurface s = ism::image_surface(image);
  // The octahedron with each face cut into ((n - 1) / 2)^2 triangles: 4 ((n - 1) / 2)^2 + 2
  // vertices.
  CHECK(s.points.size() == 4 * 128 * 128 + 2);
  CHECK(s.faces.size() == 2 * 256 * 256);
  const ism::TopologyReport top = topology_of(s.points, s.faces);
  CHECK(top.manifold());
  CHECK(top.consistently_oriented());
  CHECK(top.genus() == 0);
  // The octahedron's six corners have valence 4, every other vertex 6.
  CHECK(valence_histogram(s.points.size(), s.faces) ==
        std::map<std::size_t, std::size_t>{{4, 6}, {6, s.points.size() - 6}});
  CHECK(hausdorff_percent(spot, s.points, s.faces) < 2.0);
}

TEST_CASE("semi-regular remeshes over each domain: counts, genus, valences", "[remesh]") {
  SECTION("torus domain, a genus-1 mesh") {
    const ism::Mesh mesh = ism::read_mesh(ism::test::shared_mesh("HomologyInference/bob_tri.obj"));
    const ism::BaseDomainMap map = ism::certified_base_domain_map(mesh, ism::BaseDomain::torus);
    REQUIRE(map.certificate.valid);
    const ism::Remesh r = ism::remesh_over_torus(mesh, map.torus, 4);
    CHECK(r.points.size() == 9u * 256u);
    const auto faces = as_faces(r.triangles);
    const ism::TopologyReport top = topology_of(r.points, faces);
    CHECK(top.manifold());
    CHECK(top.genus() == 1);
    CHECK(valence_histogram(r.points.size(), faces) == std::map<std::size_t, std::size_t>{{6, 9u * 256u}});
    CHECK(hausdorff_percent(mesh, r.points, faces) < 3.0);
  }
  SECTION("tetrahedron and octahedron, a genus-0 mesh") {
    const ism::Mesh mesh = ism::read_mesh(ism::test::shared_mesh("cgal/cow.off"));
    for (const ism::BaseDomain domain : {ism::BaseDomain::tetrahedron, ism::BaseDomain::octahedron}) {
      const ism::BaseDomainMap map = ism::certified_base_domain_map(mesh, domain);
      REQUIRE(map.certificate.valid);
      const ism::Remesh r = ism::remesh_over_polyhedron(mesh, map.sphere_xyz, domain, 5);
      const auto faces = as_faces(r.triangles);
      const ism::TopologyReport top = topology_of(r.points, faces);
      CHECK(top.manifold());
      CHECK(top.consistently_oriented());
      CHECK(top.genus() == 0);
      CHECK(r.points.size() == (domain == ism::BaseDomain::tetrahedron ? 2 : 4) * 1024u + 2);
    }
  }
  SECTION("a genus that no domain takes is refused by name") {
    const ism::Mesh mesh = ism::read_mesh(ism::test::shared_mesh("HomologyInference/double_torus_blocky.obj"));
    CHECK_THROWS_WITH(ism::certified_base_domain_map(mesh, ism::BaseDomain::torus),
                      Catch::Contains("genus 2 does not fit the torus"));
  }
}
