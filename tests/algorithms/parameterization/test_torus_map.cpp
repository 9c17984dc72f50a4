// The flat torus map (GGT's Tutte embedding on the torus) certifies on real genus-1
// meshes and on skewed synthetic ones, and its certificate rejects what only looks
// like an embedding: a chart with every face positive that covers the torus four
// times, a folded face, shifts that do not close.
#include <catch2/catch.hpp>

#include <cmath>

#include "algorithms/parameterization/torus_map.h"
#include "kernel/error.h"
#include "kernel/mesh.h"
#include "tests/mesh_builders.h"
#include "tests/test_paths.h"
#include "validation/embedding_certificate.h"

namespace {

using ism::TorusChart;

// The chart composed with (x, y) -> (2x, 2y) on the torus: still positive everywhere,
// a covering of degree four.
TorusChart doubled(const ism::Mesh& mesh, const TorusChart& chart) {
  TorusChart out;
  std::vector<std::array<int, 2>> cell;
  for (const ism::Point_2& p : chart.uv) {
    const double x = 2 * p.x(), y = 2 * p.y();
    cell.push_back({static_cast<int>(std::floor(x)), static_cast<int>(std::floor(y))});
    out.uv.emplace_back(x - std::floor(x), y - std::floor(y));
  }
  out.shift.resize(chart.shift.size());
  for (const ism::Halfedge_index h : mesh.halfedges()) {
    const auto s = cell[mesh.source(h).idx()], t = cell[mesh.target(h).idx()];
    for (int k = 0; k < 2; ++k) out.shift[h.idx()][k] = 2 * chart.shift[h.idx()][k] + t[k] - s[k];
  }
  return out;
}

void check_certified(const ism::Mesh& mesh, ism::WeightScheme weights) {
  ism::TorusMapOptions options;
  options.weights = weights;
  const ism::TorusMap map = ism::map_to_flat_torus(mesh, options);
  REQUIRE(map.chart.uv.size() == mesh.number_of_vertices());
  for (const ism::Point_2& p : map.chart.uv) {
    REQUIRE(p.x() >= 0);
    REQUIRE(p.x() < 1);
    REQUIRE(p.y() >= 0);
    REQUIRE(p.y() < 1);
  }
  const ism::EmbeddingCertificate c = ism::certify_torus_embedding(mesh, map.chart);
  INFO(c.failure);
  REQUIRE(c.valid);
  CHECK(c.covering_degree == 1);
  CHECK(c.flipped == 0);
  CHECK(c.min_signed_area > 0);
  // A map that did not collapse has positive energy; that the basis is the reduced one
  // is checked on the grid torus below, where any shear would lengthen the edges.
  CHECK(map.dirichlet_energy > 0);
}

}  // namespace

TEST_CASE("flat torus maps of real genus-1 meshes certify", "[parameterization][torus]") {
  const std::string bob = ism::test::shared_mesh("HomologyInference/bob_tri.obj");
  const std::string rocker = ism::test::shared_mesh("common-3d-test-models/rocker-arm.obj");
  SECTION("bob, mean value weights") { check_certified(ism::read_mesh(bob), ism::WeightScheme::mean_value); }
  SECTION("bob, Tutte's uniform weights") { check_certified(ism::read_mesh(bob), ism::WeightScheme::uniform); }
  SECTION("rocker arm, mean value weights") { check_certified(ism::read_mesh(rocker), ism::WeightScheme::mean_value); }
}

TEST_CASE("flat torus maps of skewed synthetic tori certify", "[parameterization][torus]") {
  // A thin tube (r / R = 1e-3) and a tube twisted by five steps per turn.
  check_certified(ism::test::torus(40, 12, 1.0, 1e-3), ism::WeightScheme::mean_value);
  check_certified(ism::test::torus(30, 9, 2.0, 0.7, 5), ism::WeightScheme::mean_value);
  check_certified(ism::test::torus(3, 3, 2.0, 1.0), ism::WeightScheme::uniform);
}

TEST_CASE("the basis is reduced: the torus of revolution maps without shear", "[parameterization][torus]") {
  // Tutte's map of the regular grid torus is the grid itself, up to the basis: with the
  // reduced basis every edge is axis-parallel or diagonal, of length 1/n or sqrt(2)/n.
  const int n = 12;
  const ism::Mesh mesh = ism::test::torus(n, n);
  ism::TorusMapOptions options;
  options.weights = ism::WeightScheme::uniform;
  const ism::TorusMap map = ism::map_to_flat_torus(mesh, options);
  for (const ism::Halfedge_index h : mesh.halfedges()) {
    const ism::Point_2 s = map.chart.uv[mesh.source(h).idx()], t = map.chart.uv[mesh.target(h).idx()];
    const double dx = t.x() + map.chart.shift[h.idx()][0] - s.x(), dy = t.y() + map.chart.shift[h.idx()][1] - s.y();
    const double length = std::hypot(dx, dy) * n;
    REQUIRE((std::abs(length - 1) < 1e-9 || std::abs(length - std::sqrt(2.0)) < 1e-9));
  }
}

TEST_CASE("the torus certificate rejects coverings, folds and open shifts", "[validation][torus]") {
  const ism::Mesh mesh = ism::test::torus(16, 8);
  const ism::TorusMap map = ism::map_to_flat_torus(mesh);
  REQUIRE(ism::certify_torus_embedding(mesh, map.chart).valid);

  SECTION("degree four, every face positive") {
    const ism::EmbeddingCertificate c = ism::certify_torus_embedding(mesh, doubled(mesh, map.chart));
    CHECK_FALSE(c.valid);
    CHECK(c.flipped == 0);
    CHECK(c.degenerate == 0);
    CHECK(c.covering_degree == 4);
    CHECK(c.failure == "the faces cover the torus 4 times");
  }
  SECTION("a vertex moved across its ring folds a face") {
    TorusChart bad = map.chart;
    const ism::Vertex_index v(5);
    const ism::Halfedge_index h = mesh.halfedge(v);  // a halfedge into v
    const ism::Point_2 s = bad.uv[mesh.source(h).idx()];
    // Put v just beyond its neighbour, seen from v's old place.
    const ism::Point_2 old = bad.uv[v.idx()];
    const double x = s.x() + (s.x() - old.x()), y = s.y() + (s.y() - old.y());
    const double fx = std::floor(x), fy = std::floor(y);
    bad.uv[v.idx()] = ism::Point_2(x - fx, y - fy);
    for (const ism::Halfedge_index g : mesh.halfedges()) {
      if (mesh.target(g) == v) {
        bad.shift[g.idx()][0] += static_cast<int>(fx);
        bad.shift[g.idx()][1] += static_cast<int>(fy);
      }
      if (mesh.source(g) == v) {
        bad.shift[g.idx()][0] -= static_cast<int>(fx);
        bad.shift[g.idx()][1] -= static_cast<int>(fy);
      }
    }
    const ism::EmbeddingCertificate c = ism::certify_torus_embedding(mesh, bad);
    CHECK_FALSE(c.valid);
    CHECK(c.flipped > 0);
  }
  SECTION("shifts that do not cancel") {
    TorusChart bad = map.chart;
    bad.shift[7][0] += 1;
    const ism::EmbeddingCertificate c = ism::certify_torus_embedding(mesh, bad);
    CHECK_FALSE(c.valid);
    CHECK(c.failure.find("do not cancel") != std::string::npos);
  }
  SECTION("shifts that do not close around a face") {
    TorusChart bad = map.chart;
    const ism::Halfedge_index h(7);
    bad.shift[h.idx()][1] += 1;
    bad.shift[mesh.opposite(h).idx()][1] -= 1;
    const ism::EmbeddingCertificate c = ism::certify_torus_embedding(mesh, bad);
    CHECK_FALSE(c.valid);
    CHECK(c.failure.find("do not sum to zero") != std::string::npos);
  }
}

TEST_CASE("the flat torus map refuses what is not a closed genus-1 mesh", "[parameterization][torus]") {
  CHECK_THROWS_AS(ism::map_to_flat_torus(ism::test::grid(3)), ism::PreconditionError);
  CHECK_THROWS_AS(ism::map_to_flat_torus(ism::read_mesh(ism::test::shared_mesh("HomologyInference/double_torus_blocky.obj"))),
                  ism::PreconditionError);
}
