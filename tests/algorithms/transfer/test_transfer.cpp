// Attribute transfer through a map: exact on shared vertices, linear on faces. The
// overlay of two different triangulations of the unit square is the identity in space,
// so transferring A's positions to B must give B's positions.
#include <catch2/catch.hpp>

#include "algorithms/transfer/transfer.h"
#include "tests/brute_force_overlay.h"

namespace ism {
namespace {

std::vector<double> flatten(const std::vector<Point_3>& points) {
  std::vector<double> out;
  for (const Point_3& p : points) out.insert(out.end(), {p.x(), p.y(), p.z()});
  return out;
}

}  // namespace

TEST_CASE("transfer through the identity map returns the values bit for bit", "[algorithms][transfer]") {
  std::vector<Point_3> points;
  std::vector<Triangle> tris;
  test::square_grid(3, false, points, tris);
  const InterSurfaceMap map = test::identity_map(points, tris);
  std::vector<double> values;
  for (std::size_t v = 0; v < points.size(); ++v) values.insert(values.end(), {0.1 * double(v), 1.0 / (1.0 + double(v))});
  CHECK(transfer_vertex_values(map, MapSide::a, values, 2) == values);
  CHECK(transfer_vertex_values(map, MapSide::b, values, 2) == values);
}

TEST_CASE("transfer is linear on faces: positions through an overlay map land on the other mesh",
          "[algorithms][transfer]") {
  const InterSurfaceMap map = test::overlay_map(5, 7);
  const std::vector<double> to_b = transfer_vertex_values(map, MapSide::a, flatten(map.mesh_a.points), 3);
  const std::vector<double> b = flatten(map.mesh_b.points);
  REQUIRE(to_b.size() == b.size());
  for (std::size_t i = 0; i < b.size(); ++i) CHECK(to_b[i] == Approx(b[i]).margin(1e-15));
  const std::vector<double> to_a = transfer_vertex_values(map, MapSide::b, b, 3);
  const std::vector<double> a = flatten(map.mesh_a.points);
  for (std::size_t i = 0; i < a.size(); ++i) CHECK(to_a[i] == Approx(a[i]).margin(1e-15));
  // Position colours span [0, 1] in each coordinate that varies.
  const std::vector<double> colors = position_colors(map.mesh_a);
  CHECK(*std::min_element(colors.begin(), colors.end()) == 0.0);
  CHECK(*std::max_element(colors.begin(), colors.end()) == 1.0);
}

}  // namespace ism
