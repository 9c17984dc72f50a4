// Shape spaces (algorithms/morph/shape_space.h): PCA of shapes on a line recovers that
// line as the only mode with its sample variance; modes are orthonormal and their sign
// fixed; blends are affine combinations; an identity map resamples a mesh onto itself.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "algorithms/morph/shape_space.h"
#include "kernel/mesh.h"
#include "tests/brute_force_overlay.h"
#include "tests/test_paths.h"

namespace ism {
namespace {

double dot(const Shape& a, const Shape& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

}  // namespace

TEST_CASE("PCA of shapes along one direction: one mode, that direction, its variance", "[morph][space]") {
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  Shape base(30), d(30);
  for (std::size_t i = 0; i < base.size(); ++i) base[i] = normal(rng), d[i] = normal(rng);
  std::vector<Shape> shapes;
  for (const double s : {0.0, 1.0, 2.0, 5.0}) shapes.push_back(blend_shapes({base, d}, {1.0, s}));
  const ShapeSpace space = principal_shapes(shapes);
  REQUIRE(space.modes.size() == 1);
  const double norm = std::sqrt(dot(d, d));
  CHECK(std::abs(dot(space.modes[0], d)) / norm == Approx(1.0).epsilon(1e-12));
  CHECK(dot(space.modes[0], space.modes[0]) == Approx(1.0).epsilon(1e-12));
  // Sample variance of s = 0, 1, 2, 5 (mean 2): (4 + 1 + 0 + 9) / 3, times |d|^2.
  CHECK(space.variances[0] == Approx(14.0 / 3.0 * norm * norm).epsilon(1e-10));
  for (std::size_t i = 0; i < base.size(); ++i) CHECK(space.mean[i] == Approx(base[i] + 2.0 * d[i]).margin(1e-12));
  const Shape plus = along_mode(space, 0, 1.0);
  double step = 0;
  for (std::size_t i = 0; i < plus.size(); ++i) step += (plus[i] - space.mean[i]) * (plus[i] - space.mean[i]);
  CHECK(std::sqrt(step) == Approx(std::sqrt(space.variances[0])).epsilon(1e-12));
  CHECK_THROWS(along_mode(space, 1, 1.0));
}

TEST_CASE("PCA of random shapes: orthonormal modes by decreasing variance, deterministic signs", "[morph][space]") {
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  std::vector<Shape> shapes(6, Shape(45));
  for (Shape& s : shapes)
    for (double& x : s) x = normal(rng);
  const ShapeSpace space = principal_shapes(shapes);
  REQUIRE(space.modes.size() == 5);  // k - 1 after centring
  for (std::size_t a = 0; a < 5; ++a) {
    if (a > 0) CHECK(space.variances[a] <= space.variances[a - 1]);
    for (std::size_t b = 0; b < 5; ++b) CHECK(dot(space.modes[a], space.modes[b]) == Approx(a == b ? 1.0 : 0.0).margin(1e-10));
    std::size_t strongest = 0;
    for (std::size_t c = 1; c < 45; ++c)
      if (std::abs(space.modes[a][c]) > std::abs(space.modes[a][strongest])) strongest = c;
    CHECK(space.modes[a][strongest] > 0);
  }
  // Identical shapes have no mode; blends check their inputs.
  CHECK(principal_shapes({shapes[0], shapes[0], shapes[0]}).modes.empty());
  CHECK_THROWS(blend_shapes({shapes[0]}, {0.5, 0.5}));
  CHECK_THROWS(principal_shapes({}));
}

TEST_CASE("an identity map resamples its mesh onto itself, a moved copy onto the moved shape", "[morph][space]") {
  const Mesh mesh = read_mesh(test::shared_mesh("cgal/sphere.off"));
  InterSurfaceMap map = test::identity_map(mesh_points(mesh), mesh_triangles(mesh));
  CHECK(resampled_shape(map) == reference_shape(map));
  for (Point_3& p : map.mesh_b.points) p = Point_3(2 * p.x() + 1, p.y(), p.z());
  const Shape moved = resampled_shape(map), reference = reference_shape(map);
  for (std::size_t i = 0; i < reference.size(); i += 3) CHECK(moved[i] == 2 * reference[i] + 1);
}

}  // namespace ism
