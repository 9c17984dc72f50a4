// The bytes of small maps of shared pairs, through the library pipeline as `ism map`
// runs it, against hashes committed when the rounding went from rationals to the
// error-bounded filter (issue 12: speed-ups keep the same cells, the same certified
// maps, byte-identical map files). The hashes are of files written by the release
// before the filter. A change meant to alter the maps updates them and says why.
#include <catch2/catch.hpp>

#include "algorithms/partition/feature_input.h"
#include "algorithms/pipeline/map_pipeline.h"
#include "kernel/io/map_file.h"
#include "kernel/io/read_mesh.h"
#include "kernel/mesh_hash.h"
#include "tests/test_paths.h"

namespace ism {
namespace {

std::string map_hash(const std::string& mesh_a, const std::string& mesh_b, const std::string& pairs, MapMethod method) {
  const Mesh a = read_mesh(test::shared_mesh(mesh_a)), b = read_mesh(test::shared_mesh(mesh_b));
  MapPipelineOptions options;
  options.method = method;
  const FeaturePairs features = pairs.empty() ? FeaturePairs{} : read_feature_pairs(test::fixture(pairs));
  const MapPipelineResult result = compute_map(a, b, features, options);
  REQUIRE(result.certificate.valid);
  return hash_hex(bytes_hash(format_map(result.map)));
}

}  // namespace

TEST_CASE("maps of small shared pairs keep their committed bytes", "[map][hash]") {
  SECTION("sphere / ellipsoid, Kanai's tiles (6 features)") {
    CHECK(map_hash("cgal/sphere.off", "cgal/ellipsoid.off", "partition/sphere_cube.pairs", MapMethod::kanai) ==
          "9d2880078c6acc40");
  }
  SECTION("sphere / ellipsoid, ISM") {
    CHECK(map_hash("cgal/sphere.off", "cgal/ellipsoid.off", "partition/sphere_cube.pairs", MapMethod::ism) ==
          "f66386554b72fc82");
  }
  SECTION("sphere / ellipsoid, sphere overlay") {
    CHECK(map_hash("cgal/sphere.off", "cgal/ellipsoid.off", "", MapMethod::sphere) == "444cb19c4e1654a4");
  }
  SECTION("nefertiti / blob (a boundary), Kanai's tiles") {
    CHECK(map_hash("cgal/nefertiti.off", "cgal/blob.off", "partition/nefertiti_blob.pairs", MapMethod::kanai) ==
          "ce8f8ec1a59cd418");
  }
}

}  // namespace ism
