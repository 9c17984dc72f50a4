// Disk maps: every method certified on every shared disk mesh, boundary shapes,
// preconditions, and adversarial meshes where double-precision Tutte fails.
#include <catch2/catch.hpp>

#include "algorithms/parameterization/disk_map.h"
#include "algorithms/parameterization/untangle.h"
#include "kernel/boundary_loops.h"
#include "kernel/error.h"
#include "kernel/predicates.h"
#include "tests/manifest.h"
#include "tests/mesh_builders.h"
#include "tests/test_paths.h"
#include "validation/embedding_certificate.h"

namespace {

using ism::DiskMethod;

const DiskMethod all_methods[] = {DiskMethod::tutte,    DiskMethod::floater,    DiskMethod::harmonic,
                                  DiskMethod::eck,      DiskMethod::mean_value, DiskMethod::area_preserving};

// Methods whose weights are positive by construction: they must succeed themselves.
bool has_positive_weights(DiskMethod m) { return m != DiskMethod::harmonic && m != DiskMethod::eck; }

ism::Mesh shared(const std::string& file) { return ism::read_mesh(ism::test::shared_mesh(file)); }

}  // namespace

TEST_CASE("every method certifies on every shared disk mesh", "[algorithms][parameterization][shared]") {
  std::size_t meshes = 0;
  for (const ism::test::ManifestRow& row : ism::test::read_manifest()) {
    if (!row.is_disk()) continue;
    ++meshes;
    const ism::Mesh mesh = shared(row.file);
    for (DiskMethod method : all_methods) {
      INFO(row.file << " " << ism::to_string(method));
      ism::DiskMapOptions options;
      options.method = method;
      const ism::DiskMap map = ism::map_to_disk(mesh, options);
      const ism::EmbeddingCertificate c = ism::certify_disk_embedding(mesh, map.uv);
      INFO(c.failure);
      CHECK(c.valid);
      CHECK(c.flipped == 0);
      CHECK(c.degenerate == 0);
      CHECK(c.min_signed_area > 0);
      CHECK(map.locally_injective == c.valid);
      if (has_positive_weights(method)) CHECK(map.method_used == method);
    }
  }
  CHECK(meshes >= 7);
}

TEST_CASE("Kanai's Eck weights give the cotangent harmonic map", "[algorithms][parameterization][shared]") {
  for (const char* file : {"cgal/nefertiti.off", "cgal/mushroom.off"}) {
    const ism::Mesh mesh = shared(file);
    ism::DiskMapOptions eck, harmonic;
    eck.method = DiskMethod::eck;
    harmonic.method = DiskMethod::harmonic;
    eck.allow_fallback = harmonic.allow_fallback = false;
    const auto a = ism::map_to_disk(mesh, eck).uv;
    const auto b = ism::map_to_disk(mesh, harmonic).uv;
    double worst = 0;
    for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::sqrt(CGAL::squared_distance(a[i], b[i])));
    CHECK(worst < 1e-9);
  }
}

TEST_CASE("square and n-gon boundaries put corners exactly at the corners", "[algorithms][parameterization][shared]") {
  const ism::Mesh mesh = shared("cgal/nefertiti.off");
  const std::vector<ism::Vertex_index> loop = ism::boundary_loops(mesh).at(0);

  ism::DiskMapOptions square;
  square.method = DiskMethod::tutte;
  square.boundary.shape = ism::BoundaryShape::square;
  const ism::DiskMap s = ism::map_to_disk(mesh, square);
  CHECK(ism::certify_disk_embedding(mesh, s.uv).valid);
  std::size_t corners = 0;
  for (ism::Vertex_index v : loop) {
    const ism::Point_2& p = s.uv[v.idx()];
    CHECK((p.x() == 0 || p.x() == 1 || p.y() == 0 || p.y() == 1));  // on the square, exactly
    if ((p.x() == 0 || p.x() == 1) && (p.y() == 0 || p.y() == 1)) ++corners;
  }
  CHECK(corners == 4);

  // Kanai: the corresponding vertices at the corners of a regular n-gon.
  ism::DiskMapOptions ngon;
  ngon.method = DiskMethod::eck;
  ngon.boundary.shape = ism::BoundaryShape::regular_polygon;
  const std::size_t n_loop = loop.size();
  REQUIRE(n_loop >= 10);
  ngon.boundary.corners = {loop[0], loop[n_loop / 5], loop[2 * n_loop / 5], loop[3 * n_loop / 5], loop[4 * n_loop / 5]};
  const ism::DiskMap n = ism::map_to_disk(mesh, ngon);
  CHECK(ism::certify_disk_embedding(mesh, n.uv).valid);
  for (std::size_t k = 0; k < 5; ++k) {
    const double a = 2 * 3.14159265358979323846 * static_cast<double>(k) / 5;
    CHECK(n.uv[ngon.boundary.corners[k].idx()] == ism::Point_2(std::cos(a), std::sin(a)));
  }
  // A side vertex lies on its side (up to the rounding of its interpolation).
  const ism::Point_2 mid = n.uv[loop[n_loop / 10].idx()];
  const ism::Point_2 a = n.uv[loop[0].idx()], b = n.uv[loop[n_loop / 5].idx()];
  const double cross = (b.x() - a.x()) * (mid.y() - a.y()) - (b.y() - a.y()) * (mid.x() - a.x());
  CHECK(std::abs(cross) < 1e-15);
}

TEST_CASE("bad boundary specifications are precondition errors", "[algorithms][parameterization][shared]") {
  const ism::Mesh mesh = shared("cgal/nefertiti.off");
  const std::vector<ism::Vertex_index> loop = ism::boundary_loops(mesh).at(0);
  ism::DiskMapOptions o;
  o.boundary.shape = ism::BoundaryShape::regular_polygon;
  const std::size_t n = loop.size();
  o.boundary.corners = {loop[n / 3], loop[0], loop[2 * n / 3]};  // out of boundary order
  CHECK_THROWS_AS(ism::map_to_disk(mesh, o), ism::PreconditionError);
  ism::Vertex_index interior = *mesh.vertices().begin();
  while (mesh.is_border(interior)) interior = ism::Vertex_index(interior.idx() + 1);
  o.boundary.corners = {loop[0], loop[n / 3], interior};  // not on the boundary
  CHECK_THROWS_AS(ism::map_to_disk(mesh, o), ism::PreconditionError);
  o.boundary.corners = {loop[0], loop[n / 3]};
  o.boundary.shape = ism::BoundaryShape::convex_polygon;
  o.boundary.polygon = {ism::Point_2(0, 0), ism::Point_2(1, 0)};
  CHECK_THROWS_AS(ism::map_to_disk(mesh, o), ism::PreconditionError);
  // A pentagram turns left everywhere but is not convex.
  o.boundary.corners = {loop[0], loop[n / 5], loop[2 * n / 5], loop[3 * n / 5], loop[4 * n / 5]};
  o.boundary.polygon.clear();
  for (int k = 0; k < 5; ++k) {
    const double a = 4 * 3.14159265358979323846 * k / 5;
    o.boundary.polygon.emplace_back(std::cos(a), std::sin(a));
  }
  CHECK_THROWS_AS(ism::map_to_disk(mesh, o), ism::PreconditionError);
  CHECK_THROWS_AS(ism::map_to_disk(shared("cgal/sphere.off")), ism::PreconditionError);  // closed
  CHECK_THROWS_AS(ism::map_to_disk(shared("cgal/head.off")), ism::PreconditionError);    // 3 loops
}

namespace {

ism::DiskMapOptions nested_options(double cx, bool repair) {
  ism::DiskMapOptions o;
  o.method = DiskMethod::tutte;
  o.allow_fallback = repair;
  o.boundary.shape = ism::BoundaryShape::convex_polygon;
  o.boundary.corners = {ism::Vertex_index(0), ism::Vertex_index(1), ism::Vertex_index(2)};
  o.boundary.polygon = {ism::Point_2(cx + 1, 0.3), ism::Point_2(cx - 0.5, 0.3 + 0.8660254037844386),
                        ism::Point_2(cx - 0.5, 0.3 - 0.8660254037844386)};
  return o;
}

}  // namespace

TEST_CASE("double-precision Tutte degenerates on nested triangles; the certifier catches it, repair fixes it",
          "[algorithms][parameterization][adversarial]") {
  // Twenty nested layers around (100, 0.3): the innermost triangles differ in the last
  // bits of their coordinates. The exact Tutte map is valid (Tutte's theorem).
  const ism::Mesh mesh = ism::test::nested_triangles(20, 100, 0.3);
  const ism::DiskMap raw = ism::map_to_disk(mesh, nested_options(100, false));
  const ism::EmbeddingCertificate before = ism::certify_disk_embedding(mesh, raw.uv);
  CHECK_FALSE(before.valid);
  CHECK(before.degenerate + before.flipped > 0);
  CHECK_FALSE(raw.locally_injective);

  const ism::DiskMap repaired = ism::map_to_disk(mesh, nested_options(100, true));
  const ism::EmbeddingCertificate after = ism::certify_disk_embedding(mesh, repaired.uv);
  CHECK(after.valid);
  CHECK(repaired.locally_injective);
  REQUIRE_FALSE(repaired.fallbacks.empty());
  CHECK_THAT(repaired.fallbacks.front(), Catch::Contains("local untangling"));
}

TEST_CASE("a map below double resolution is reported as uncertified, never as valid",
          "[algorithms][parameterization][adversarial]") {
  const ism::Mesh mesh = ism::test::nested_triangles(26, 0.7, 0.3);
  const ism::DiskMap map = ism::map_to_disk(mesh, nested_options(0.7, true));
  CHECK_FALSE(map.locally_injective);
  CHECK(map.non_positive_faces > 0);
  CHECK_FALSE(ism::certify_disk_embedding(mesh, map.uv).valid);
}

TEST_CASE("untangling moves a pushed vertex back into its kernel", "[algorithms][parameterization]") {
  const ism::Mesh mesh = ism::test::grid(8);
  ism::DiskMapOptions o;
  o.method = DiskMethod::tutte;
  o.boundary.shape = ism::BoundaryShape::square;
  ism::DiskMap map = ism::map_to_disk(mesh, o);
  REQUIRE(ism::certify_disk_embedding(mesh, map.uv).valid);
  // Push the vertex at grid (4, 4) across one of its neighbours.
  const ism::Vertex_index v(4 * 9 + 4);
  const ism::Point_2 over = map.uv[mesh.target(ism::outgoing_halfedges_ccw(mesh, v).front()).idx()];
  const ism::Point_2 from = map.uv[v.idx()];
  map.uv[v.idx()] = ism::Point_2(over.x() + 0.5 * (over.x() - from.x()), over.y() + 0.5 * (over.y() - from.y()));
  REQUIRE_FALSE(ism::non_positive_faces(mesh, map.uv).empty());
  std::vector<bool> fixed(mesh.number_of_vertices(), false);
  const std::vector<ism::Vertex_index> loop = ism::boundary_loops(mesh).at(0);
  for (ism::Vertex_index b : loop) fixed[b.idx()] = true;
  const ism::UntangleReport report = ism::untangle(mesh, map.uv, fixed, 10);
  CHECK(report.remaining_non_positive == 0);
  CHECK(report.moves >= 1);
  CHECK(ism::certify_disk_embedding(mesh, map.uv).valid);
}
