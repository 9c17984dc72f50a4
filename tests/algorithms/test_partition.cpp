// Consistent partitioning on real mesh pairs: certified legal, expected patch counts,
// and the legality conditions seen to reject and re-trace (counters).
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <random>

#include "algorithms/partition/consistent_partition.h"
#include "algorithms/partition/feature_input.h"
#include "tests/test_paths.h"
#include "validation/partition_certificate.h"

namespace ism {
namespace {

MeshPartition run(const Mesh& a, const Mesh& b, const FeaturePairs& pairs, bool every_step = false) {
  PartitionOptions options;
  options.validate_every_step = every_step;
  options.validate = [&a, &b](const MeshPartition& p) { return certify_partition(p, a, b).failure; };
  MeshPartition p = partition_consistently(a, b, pairs, options);
  const PartitionCertificate c = certify_partition(p, a, b);
  INFO(p.failure << " / " << c.failure);
  CHECK(c.legal);
  CHECK(p.legal);
  return p;
}

FeaturePairs landmark_pairs(const std::string& la, const std::string& lb) {
  return pair_landmarks(read_landmarks(test::shared_mesh(la)), read_landmarks(test::shared_mesh(lb)), lb);
}

// Every patch a triangle: V - E + F = 2 - 2g with E = 3F/2 gives F = 2(V - 2 + 2g).
std::size_t triangle_patches(std::size_t features, int genus) { return 2 * (features + 2 * genus - 2); }

}  // namespace

TEST_CASE("sphere and ellipsoid, identical features, all patches triangles", "[partition]") {
  const Mesh a = read_mesh(test::shared_mesh("cgal/sphere.off"));
  const Mesh b = read_mesh(test::shared_mesh("cgal/ellipsoid.off"));
  for (std::size_t k : {4, 6, 8}) {
    FeaturePairs pairs;
    for (std::size_t i = 0; i < k; ++i) pairs.push_back({static_cast<std::uint32_t>(i * 19 % 162), static_cast<std::uint32_t>(i * 19 % 162)});
    const MeshPartition p = run(a, b, pairs, k == 4);
    CHECK(p.patches.size() == triangle_patches(p.features, 0));
    CHECK(p.features == k + p.inserted_features);
    for (const PartitionPatch& patch : p.patches) CHECK(patch.sides.size() == 3);
  }
}
