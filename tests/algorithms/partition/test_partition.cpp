// Consistent partitioning on real mesh pairs: certified legal, expected patch counts,
// and the legality conditions seen to reject and re-trace (counters).
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <numeric>
#include <random>

#include "algorithms/partition/consistent_partition.h"
#include "algorithms/partition/feature_input.h"
#include "kernel/error.h"
#include "tests/test_paths.h"
#include "validation/partition_certificate.h"

namespace ism {
namespace {

MeshPartition run(const Mesh& a, const Mesh& b, const FeaturePairs& pairs, bool every_step = false) {
  PartitionOptions options;
  options.validate_every_step = every_step;
  options.validate = [&a, &b](const MeshPartition& p) { return certify_partition(p, a, b).failure; };
  options.validate_step = [&a, &b](const MeshPartition& p) { return certify_partition(p, a, b, false).failure; };
  MeshPartition p = partition_consistently(a, b, pairs, options);
  const PartitionCertificate c = certify_partition(p, a, b);
  INFO(p.failure << " / " << c.failure);
  CHECK(c.legal);
  CHECK(p.legal());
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
    // Diagonals of the first quadrilateral cross: the later one is re-traced around.
    if (k == 4) CHECK(p.counters.retraced_crossing > 0);
    CHECK(p.features == k + p.inserted_features);
    for (const PartitionPatch& patch : p.patches) CHECK(patch.sides.size() == 3);
  }
}

TEST_CASE("shared landmark pairs of genus 0, 1, 3 and 4 are partitioned and certified", "[partition]") {
  struct Pair {
    std::string a, b, la, lb;
    int genus;
  };
  const std::string s = "surface-maps-via-adaptive-triangulations/", h = "HomologyInference/";
  const std::vector<Pair> pairs{
      {s + "hand/hand_plain.obj", s + "hand/hand_vulcan.obj", s + "hand/hand_plain.pinned", s + "hand/hand_vulcan_0.pinned", 0},
      {s + "shrec/384.off", s + "shrec/398.off", s + "shrec/384.vts", s + "shrec/398.vts", 0},
      {h + "bob_tri.obj", h + "donut.obj", h + "bob_tri_donut.pinned", h + "donut_bob.pinned", 1},
      {h + "shrec07_105.off", h + "shrec07_108.off", h + "shrec07_105.vts", h + "shrec07_108.vts", 3},
      {h + "pyramid_frame_tri.obj", h + "eiffel_tower.obj", h + "pyramid_frame.pinned", h + "eiffel_tower.pinned", 4},
  };
  std::size_t sector_mismatches = 0;
  for (const Pair& pair : pairs) {
    INFO(pair.a << " / " << pair.b);
    const Mesh a = read_mesh(test::shared_mesh(pair.a)), b = read_mesh(test::shared_mesh(pair.b));
    const FeaturePairs features = landmark_pairs(pair.la, pair.lb);
    const auto start = std::chrono::steady_clock::now();
    const MeshPartition p = run(a, b, features);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    CHECK(p.features == features.size() + p.inserted_features);
    CHECK(p.patches.size() == triangle_patches(p.features, pair.genus));
    if (pair.genus == 4) CHECK(seconds < 60.0);
    sector_mismatches += p.counters.sector_mismatch;
  }
  // B's free shortest path left or entered another sector than A's; it was re-traced inside.
  CHECK(sector_mismatches > 0);
}

TEST_CASE("genus 2: double torus pair with recorded features, the legality conditions reject and re-trace", "[partition]") {
  const Mesh a = read_mesh(test::shared_mesh("HomologyInference/double_torus_round_iso.obj"));
  const Mesh b = read_mesh(test::shared_mesh("HomologyInference/double_torus_blocky.obj"));
  const FeaturePairs features = read_feature_pairs(test::fixture("partition/double_torus_round_blocky.pairs"));
  const MeshPartition p = run(a, b, features);
  CHECK(p.patches.size() == triangle_patches(p.features, 2));
  // A candidate crossing a newer path is re-traced, a cycle before the tree and a
  // separating cycle before the genus is cut are rejected.
  CHECK(p.counters.retraced_crossing > 0);
  CHECK(p.counters.rejected_cycle_before_tree > 0);
  CHECK(p.counters.rejected_separating > 0);
}

TEST_CASE("boundary pair: features on the boundary loop and inside", "[partition]") {
  const Mesh a = read_mesh(test::shared_mesh("cgal/nefertiti.off"));
  const Mesh b = read_mesh(test::shared_mesh("cgal/blob.off"));
  const MeshPartition p = run(a, b, read_feature_pairs(test::fixture("partition/nefertiti_blob.pairs")), true);
  // A disk cut into triangles with b boundary paths: F = 2V - 2 - b.
  std::size_t boundary = 0;
  for (const PartitionPath& path : p.paths) boundary += path.on_boundary;
  CHECK(boundary == 3);
  CHECK(p.patches.size() == 2 * p.features - 2 - boundary);
  CHECK(p.counters.validations > 1);
}

TEST_CASE("random consistent pairings, adjacent features, features on a boundary, too few features", "[partition]") {
  std::mt19937 random(20261214);
  const auto pick = [&random](std::size_t n, std::size_t k) {
    std::vector<std::uint32_t> ids(n);
    std::iota(ids.begin(), ids.end(), 0u);
    std::shuffle(ids.begin(), ids.end(), random);
    ids.resize(k);
    return ids;
  };
  // k distinct vertices of A paired with k distinct vertices of B in random order.
  const auto random_pairs = [&pick](std::size_t na, std::size_t nb, std::size_t k) {
    const auto ia = pick(na, k), ib = pick(nb, k);
    FeaturePairs pairs;
    for (std::size_t i = 0; i < k; ++i) pairs.push_back({ia[i], ib[i]});
    return pairs;
  };
  SECTION("sphere / ellipsoid, shuffled pairing of 4 to 12 vertices") {
    const Mesh a = read_mesh(test::shared_mesh("cgal/sphere.off")), b = read_mesh(test::shared_mesh("cgal/ellipsoid.off"));
    for (std::size_t k : {4, 7, 12}) {
      const MeshPartition p = run(a, b, random_pairs(162, 162, k));
      CHECK(p.patches.size() == triangle_patches(p.features, 0));
    }
  }
  SECTION("pipe / rotor (genus 1): random pairings and too few features") {
    const Mesh a = read_mesh(test::shared_mesh("cgal/pipe.off")), b = read_mesh(test::shared_mesh("cgal/rotor.off"));
    for (std::size_t k : {1, 4, 8, 12}) {
      const MeshPartition p = run(a, b, random_pairs(160, 600, k));
      CHECK(p.patches.size() == triangle_patches(p.features, 1));
      if (k == 1) CHECK(p.inserted_features > 0);
    }
  }
  SECTION("adjacent features: the two ends of one edge and a triangle's corners") {
    const Mesh a = read_mesh(test::shared_mesh("cgal/sphere.off")), b = read_mesh(test::shared_mesh("cgal/ellipsoid.off"));
    const auto c = face_corners(Face_index(0), a);
    FeaturePairs pairs{{c[0].idx(), c[0].idx()}, {c[1].idx(), c[1].idx()}, {c[2].idx(), c[2].idx()}, {100, 100}};
    const MeshPartition p = run(a, b, pairs);
    CHECK(p.patches.size() == triangle_patches(p.features, 0));
  }
  SECTION("nefertiti with itself: random boundary and interior features") {
    const Mesh a = read_mesh(test::shared_mesh("cgal/nefertiti.off"));
    // Boundary vertices 0, 293, 167 lie on the loop in this order (see nefertiti_blob.pairs).
    FeaturePairs pairs{{0, 0}, {293, 293}, {167, 167}};
    for (std::uint32_t v : pick(299, 40)) {
      if (pairs.size() < 7 && v != 0 && v != 293 && v != 167 && !a.is_border(Vertex_index(v))) pairs.push_back({v, v});
    }
    const MeshPartition p = run(a, a, pairs);
    CHECK(p.legal());
  }
}

}  // namespace ism

namespace ism {

TEST_CASE("Kanai mode: a cube control mesh on sphere / ellipsoid gives its six quads", "[partition]") {
  const Mesh a = read_mesh(test::shared_mesh("cgal/sphere.off")), b = read_mesh(test::shared_mesh("cgal/ellipsoid.off"));
  const FeaturePairs pairs = read_feature_pairs(test::fixture("partition/sphere_cube.pairs"));
  PartitionOptions options;
  options.control_faces = read_control_mesh(test::fixture("partition/sphere_cube.pcm"), pairs.size());
  options.validate = [&a, &b](const MeshPartition& p) { return certify_partition(p, a, b).failure; };
  options.validate_step = [&a, &b](const MeshPartition& p) { return certify_partition(p, a, b, false).failure; };
  const MeshPartition p = partition_consistently(a, b, pairs, options);
  INFO(p.failure);
  CHECK(p.legal());
  CHECK(p.patches.size() == 6);
  CHECK(p.paths.size() == 12);
  CHECK(p.inserted_features == 0);
  for (const PartitionPatch& patch : p.patches) CHECK(patch.sides.size() == 4);
  // The same quads listed clockwise are not the tiles found on the meshes.
  for (auto& face : options.control_faces) std::reverse(face.begin(), face.end());
  CHECK_FALSE(partition_consistently(a, b, pairs, options).legal());
}

}  // namespace ism

namespace ism {

// ~20 s: the genus-2 femur with 6 features needs ~21 inserted features (no tree-cotree
// fallback for the non-separating paths yet).
TEST_CASE("genus 2: femur with itself and 6 chosen features", "[partition][.slow]") {
  const Mesh a = read_mesh(test::shared_mesh("cgal/femur.off"));
  const MeshPartition p = run(a, a, read_feature_pairs(test::fixture("partition/femur_self.pairs")));
  CHECK(p.patches.size() == triangle_patches(p.features, 2));
}

}  // namespace ism

namespace ism {

TEST_CASE("a live cap on inserted features refuses exactly where the fixed cap does", "[partition]") {
  // pipe / rotor (genus 1) from 2 features: the partition must insert some.
  const Mesh a = read_mesh(test::shared_mesh("cgal/pipe.off")), b = read_mesh(test::shared_mesh("cgal/rotor.off"));
  const FeaturePairs pairs{{0, 0}, {80, 300}};
  // What a partition ends as: its inserted features and patches, or why it failed.
  const auto outcome = [&](std::size_t fixed, const std::atomic<std::size_t>* live) {
    PartitionOptions options;
    options.validate = [&a, &b](const MeshPartition& p) { return certify_partition(p, a, b).failure; };
    options.max_inserted_features = fixed;
    options.inserted_limit = live;
    try {
      const MeshPartition p = partition_consistently(a, b, pairs, options);
      return std::make_pair(p.legal() ? std::to_string(p.patches.size()) + " patches" : "illegal: " + p.failure,
                            p.inserted_features);
    } catch (const PreconditionError& e) {
      return std::make_pair(std::string("refused: ") + e.what(), std::size_t(0));
    }
  };
  const auto free = outcome(64, nullptr);
  INFO(free.first);
  REQUIRE(free.first.find(" patches") != std::string::npos);
  const std::size_t n = free.second;
  REQUIRE(n > 0);
  for (const std::size_t cap : {n - 1, n, n + 1}) {
    INFO("cap " << cap);
    const std::atomic<std::size_t> live{cap};
    CHECK(outcome(cap, nullptr) == outcome(64, &live));
  }
  CHECK(outcome(n, nullptr) == free);
  CHECK(outcome(n - 1, nullptr) != free);
}

}  // namespace ism
