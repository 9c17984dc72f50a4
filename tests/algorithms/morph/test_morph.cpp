// Linear morph frames over the merged mesh: the end frames are both shapes bit for bit
// and a mid frame is the average of the two geometries, here on a map whose B is A
// moved rigidly (so every mid frame is A moved by t times the translation).
#include <catch2/catch.hpp>

#include "algorithms/morph/morph.h"
#include "tests/brute_force_overlay.h"

namespace ism {

TEST_CASE("morph frames: ends exact, mid frames on the linear path", "[algorithms][morph]") {
  InterSurfaceMap map = test::overlay_map(4, 6);
  const Vector_3 shift(0.25, -1.5, 3.0);
  for (Point_3& p : map.mesh_b.points) p = p + shift;
  const MorphMesh morph = morph_mesh(map);
  REQUIRE(morph.on_a.size() == map.nodes.size());
  CHECK(morph_frame(morph, 0.0) == morph.on_a);
  CHECK(morph_frame(morph, 1.0) == morph.on_b);
  for (const double t : {0.25, 0.5, 0.75}) {
    const std::vector<Point_3> frame = morph_frame(morph, t);
    for (std::size_t i = 0; i < frame.size(); ++i) {
      const Point_3 expected = morph.on_a[i] + t * shift;
      CHECK(frame[i].x() == Approx(expected.x()).margin(1e-14));
      CHECK(frame[i].y() == Approx(expected.y()).margin(1e-14));
      CHECK(frame[i].z() == Approx(expected.z()).margin(1e-14));
    }
  }
  // The merged mesh's triangles are the cells' fans: at least one per cell.
  CHECK(morph.triangles.size() >= map.cell_count());
}

}  // namespace ism
