// The sphere map's stretch optimization keeps every face positive at every step (so
// its result certifies) and lowers Sander's L2 stretch by an order of magnitude on a
// real, non-star-shaped mesh.
#include <catch2/catch.hpp>

#include "algorithms/parameterization/sphere_map.h"
#include "algorithms/parameterization/sphere_stretch.h"
#include "tests/test_paths.h"
#include "validation/embedding_certificate.h"

TEST_CASE("stretch optimization of a sphere map: certified, and much less stretched", "[parameterization][sphere]") {
  const ism::Mesh cow = ism::read_mesh(ism::test::shared_mesh("cgal/cow.off"));
  ism::SphereMapOptions options;
  options.method = ism::SphereMethod::simplification;
  const ism::SphereMap start = ism::map_to_sphere(cow, options);
  REQUIRE(ism::certify_sphere_embedding(cow, start.xyz).valid);
  const ism::SphereStretch lower = ism::reduce_sphere_stretch(cow, start.xyz);
  INFO("stretch " << lower.before << " -> " << lower.after << " in " << lower.passes << " passes");
  CHECK(lower.moves > 0);
  CHECK(lower.after < 0.1 * lower.before);
  CHECK(ism::non_positive_sphere_faces(cow, lower.xyz).empty());
  const ism::EmbeddingCertificate c = ism::certify_sphere_embedding(cow, lower.xyz);
  INFO(c.failure);
  CHECK(c.valid);
  // Deterministic: the same start gives the same bits.
  CHECK(ism::reduce_sphere_stretch(cow, start.xyz).xyz == lower.xyz);
}
