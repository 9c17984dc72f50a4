// The symmetric L2 stretch weights each direction by its image's area (Sander et al.
// 2001): an isometry scores 1, a conformal but area-distorting map clearly more.
#include <catch2/catch.hpp>

#include <cmath>

#include "algorithms/map/stretch.h"
#include "kernel/io/read_mesh.h"
#include "kernel/mesh.h"
#include "tests/test_paths.h"

namespace ism {
namespace {

struct Surface {
  std::vector<Point_3> points;
  std::vector<Triangle> triangles;
};

// The shared sphere mesh with its vertices pushed onto the unit sphere.
Surface unit_sphere() {
  const Mesh mesh = read_mesh(test::shared_mesh("cgal/sphere.off"));
  Surface s{mesh_points(mesh), mesh_triangles(mesh)};
  double cx = 0, cy = 0, cz = 0;
  for (const Point_3& p : s.points) cx += p.x(), cy += p.y(), cz += p.z();
  const double n = static_cast<double>(s.points.size());
  for (Point_3& p : s.points) {
    const double x = p.x() - cx / n, y = p.y() - cy / n, z = p.z() - cz / n;
    const double r = std::sqrt(x * x + y * y + z * z);
    p = Point_3(x / r, y / r, z / r);
  }
  return s;
}

// A Mobius transformation of the unit sphere: stereographic projection from the north
// pole, scaling of the plane by k, projection back. Conformal, not area-preserving.
Point_3 mobius(const Point_3& q, double k) {
  // A tilt first, so that no vertex sits at the projection's pole.
  const double cos_t = std::cos(0.3), sin_t = std::sin(0.3);
  const Point_3 p(q.x(), cos_t * q.y() - sin_t * q.z(), sin_t * q.y() + cos_t * q.z());
  const double d = 1 - p.z();
  const double u = k * p.x() / d, v = k * p.y() / d, s = u * u + v * v;
  return {2 * u / (s + 1), 2 * v / (s + 1), (s - 1) / (s + 1)};
}

}  // namespace

TEST_CASE("an isometric copy has symmetric stretch 1", "[algorithms][map][stretch]") {
  const Surface a = unit_sphere();
  std::vector<Point_3> moved;
  const double c = std::cos(0.7), s = std::sin(0.7), scale = 3.5;  // rotation, translation, uniform scale
  for (const Point_3& p : a.points)
    moved.emplace_back(scale * (c * p.x() - s * p.y()) + 2.0, scale * (s * p.x() + c * p.y()) - 1.0, scale * p.z() + 0.5);
  const MapStretch m = map_stretch(a.points, moved, a.triangles);
  CHECK(m.triangles == a.triangles.size());
  CHECK(m.skipped == 0);
  CHECK(std::abs(m.symmetric - 1) < 1e-9);
  CHECK(std::abs(m.a_to_b - 1) < 1e-9);
  CHECK(std::abs(m.b_to_a - 1) < 1e-9);
}

TEST_CASE("a conformal, area-distorting map scores clearly above 1", "[algorithms][map][stretch]") {
  const Surface a = unit_sphere();
  double previous = 1;
  for (const double k : {1.5, 3.0}) {
    std::vector<Point_3> b;
    for (const Point_3& p : a.points) b.push_back(mobius(p, k));
    const MapStretch m = map_stretch(a.points, b, a.triangles);
    INFO("k = " << k << ": symmetric " << m.symmetric << ", a->b " << m.a_to_b << ", b->a " << m.b_to_a);
    // Conformal: G ~ g on every triangle, so only the image-area weighting sees it.
    CHECK(m.symmetric > previous + 0.1);
    CHECK(m.a_to_b > 1.05);
    CHECK(m.b_to_a > 1.05);
    previous = m.symmetric;
  }
}

TEST_CASE("stretch of the map and of its inverse are the same number", "[algorithms][map][stretch]") {
  const Surface a = unit_sphere();
  std::vector<Point_3> b;
  for (const Point_3& p : a.points) b.emplace_back(2 * p.x(), p.y(), 0.5 * p.z());  // anisotropic
  const MapStretch forward = map_stretch(a.points, b, a.triangles);
  const MapStretch backward = map_stretch(b, a.points, a.triangles);
  CHECK(forward.symmetric > 1.1);
  CHECK(std::abs(forward.symmetric - backward.symmetric) < 1e-12);
  CHECK(std::abs(forward.a_to_b - backward.b_to_a) < 1e-12);
}

// Needles: the sliver cells a certified map of two near-identical meshes is full of.
// The cotangent formula for |J|^2 sums terms of size 1 / height with opposite signs;
// at height 1e-9 it kept no correct digit and could go negative (a NaN energy on a
// certified map of the stress suite). Heights and shifts are powers of two, so every
// coordinate below moves exactly (no rounding).
TEST_CASE("needle cells keep their exact stretch", "[algorithms][map][stretch]") {
  const double h = 0x1p-30;  // about 9.3e-10
  const std::vector<Point_3> a{{0, 0, 0}, {1, 0, 0}, {0.5, h, 0}, {0.25, 0, h}};
  const std::vector<Triangle> needles{{0, 1, 2}, {1, 0, 3}};
  SECTION("an exact isometry (axes permuted, translated) scores 1") {
    std::vector<Point_3> b;
    for (const Point_3& p : a) b.emplace_back(p.z() + 3, p.x() - 1, p.y() + 0.5);
    const MapStretch m = map_stretch(a, b, needles);
    CHECK(m.skipped == 0);
    CHECK(std::abs(m.symmetric - 1) < 1e-9);
    CHECK(std::abs(m.a_to_b - 1) < 1e-9);
  }
  SECTION("doubling the length scores sqrt(5/4) in both directions") {
    // Both at unit area: singular values sqrt 2 and 1 / sqrt 2, so (G^2 + g^2) / 2 = 5/4 both ways.
    std::vector<Point_3> b;
    for (const Point_3& p : a) b.emplace_back(2 * p.x(), p.y(), p.z());
    const MapStretch m = map_stretch(a, b, needles);
    CHECK(std::abs(m.a_to_b - std::sqrt(1.25)) < 1e-9);
    CHECK(std::abs(m.b_to_a - std::sqrt(1.25)) < 1e-9);
    CHECK(std::abs(m.symmetric - std::sqrt(1.25)) < 1e-9);
  }
}

}  // namespace ism
