// Decoding a map file's places (kernel/map_place.h): the one reading shared by the
// builder, the certificate, morphs and transfers.
#include <catch2/catch.hpp>

#include "kernel/map_place.h"

namespace ism {

TEST_CASE("a map place's weights over the corners of a face that holds it, and only such a face", "[map_place]") {
  // Two triangles sharing edge {1, 2}.
  const std::vector<Triangle> triangles{{0, 1, 2}, {2, 1, 3}};
  SECTION("vertex") {
    const MapPlace v = MapPlace::vertex(2);
    CHECK(weights_in_face(v, triangles[0], 0) == std::array<double, 3>{0, 0, 1});
    CHECK(weights_in_face(v, triangles[1], 1) == std::array<double, 3>{1, 0, 0});
    CHECK_FALSE(weights_in_face(MapPlace::vertex(3), triangles[0], 0));
    const WeightedCorners c = weighted_corners(v, triangles);
    CHECK(c.count == 1);
    CHECK(c.vertices[0] == 2);
    CHECK(c.weights[0] == 1.0);
  }
  SECTION("edge: the weights follow their vertices into each face's corner order") {
    const MapPlace e = MapPlace::edge(1, 2, 0.25, 3.0);
    CHECK(weights_in_face(e, triangles[0], 0) == std::array<double, 3>{0, 0.25, 3.0});
    CHECK(weights_in_face(e, triangles[1], 1) == std::array<double, 3>{3.0, 0.25, 0});
    CHECK_FALSE(weights_in_face(MapPlace::edge(0, 1, 1, 1), triangles[1], 1));
    const WeightedCorners c = weighted_corners(e, triangles);
    CHECK(c.count == 2);
    CHECK(c.vertices == std::array<std::uint32_t, 3>{1, 2, 0});
    CHECK(c.weights == std::array<double, 3>{0.25, 3.0, 0});
  }
  SECTION("face: only in its own face, corners in the file's order") {
    const MapPlace f = MapPlace::face(1, 1, 2, 4);
    CHECK(weights_in_face(f, triangles[1], 1) == std::array<double, 3>{1, 2, 4});
    CHECK_FALSE(weights_in_face(f, triangles[0], 0));
    const WeightedCorners c = weighted_corners(f, triangles);
    CHECK(c.count == 3);
    CHECK(c.vertices == std::array<std::uint32_t, 3>{2, 1, 3});
    CHECK_THROWS_AS(weighted_corners(MapPlace::face(5, 1, 1, 1), triangles), std::out_of_range);
  }
}

}  // namespace ism
