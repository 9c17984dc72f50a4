// Kanai-style tile maps end to end on real pairs of genus 0, 1, 2 and with boundary:
// partition -> per-tile disk maps -> exact overlays -> one map, which the independent
// certificate (validation/map_certificate.h) must accept, whose partition it checks,
// and whose morph end frames reproduce both inputs.
#include <catch2/catch.hpp>

#include <cmath>

#include "algorithms/map/tile_map.h"
#include "algorithms/morph/morph.h"
#include "algorithms/partition/consistent_partition.h"
#include "algorithms/partition/feature_input.h"
#include "kernel/io/map_file.h"
#include "tests/test_paths.h"
#include "validation/embedding_certificate.h"
#include "validation/map_certificate.h"
#include "validation/partition_certificate.h"

namespace ism {
namespace {

TileMapResult tile_map(const Mesh& a, const Mesh& b, const FeaturePairs& pairs) {
  PartitionOptions options;
  options.validate = [&a, &b](const MeshPartition& p) { return certify_partition(p, a, b).failure; };
  const MeshPartition partition = partition_consistently(a, b, pairs, options);
  REQUIRE(partition.legal());
  return map_tiles(partition, a, b, "{}");
}

// Every vertex of the mesh is exactly one node, whose end-frame position is the vertex.
void require_end_frame_reproduces(const InterSurfaceMap& map, const std::vector<Point_3>& frame, int side) {
  const MapMesh& mesh = side == 0 ? map.mesh_a : map.mesh_b;
  std::vector<int> seen(mesh.points.size(), 0);
  for (std::size_t i = 0; i < map.nodes.size(); ++i) {
    const MapPlace& place = side == 0 ? map.nodes[i].on_a : map.nodes[i].on_b;
    if (place.kind != MapPlace::Kind::vertex) continue;
    ++seen[place.ids[0]];
    REQUIRE(frame[i] == mesh.points[place.ids[0]]);
  }
  REQUIRE(std::count(seen.begin(), seen.end(), 1) == static_cast<long>(seen.size()));
}

void check_pair(const std::string& file_a, const std::string& file_b, const FeaturePairs& pairs) {
  INFO(file_a << " <-> " << file_b);
  const Mesh a = read_mesh(file_a), b = read_mesh(file_b);
  const TileMapResult result = tile_map(a, b, pairs);
  const MapCertificate certificate = certify_map(result.map);
  INFO(to_string(certificate.check) << ": " << certificate.message);
  REQUIRE(certificate.valid);
  CHECK(result.map.has_partition);
  CHECK(certificate.patches == result.map.partition.patches);
  CHECK(certificate.paths == result.map.partition.paths.size());
  CHECK(certificate.cells > a.number_of_faces());
  const MorphMesh morph = morph_mesh(result.map);
  require_end_frame_reproduces(result.map, morph_frame(morph, 0.0), 0);
  require_end_frame_reproduces(result.map, morph_frame(morph, 1.0), 1);
}

FeaturePairs landmarks(const std::string& la, const std::string& lb) {
  return pair_landmarks(read_landmarks(test::shared_mesh(la)), read_landmarks(test::shared_mesh(lb)), lb);
}

}  // namespace

TEST_CASE("tile maps: sphere and ellipsoid from 5 features, deterministic bytes", "[tile_map]") {
  const Mesh a = read_mesh(test::shared_mesh("cgal/sphere.off")), b = read_mesh(test::shared_mesh("cgal/ellipsoid.off"));
  const FeaturePairs pairs{{0, 0}, {10, 10}, {50, 50}, {100, 100}, {150, 150}};
  const TileMapResult first = tile_map(a, b, pairs);
  REQUIRE(certify_map(first.map).valid);
  CHECK(format_map(tile_map(a, b, pairs).map) == format_map(first.map));
}

TEST_CASE("tile maps refuse a partition no certificate has judged, and an illegal one", "[tile_map]") {
  const Mesh a = read_mesh(test::shared_mesh("cgal/sphere.off")), b = read_mesh(test::shared_mesh("cgal/ellipsoid.off"));
  const FeaturePairs pairs = read_feature_pairs(test::fixture("partition/sphere_cube.pairs"));
  MeshPartition traced = partition_consistently(a, b, pairs);  // no validator
  REQUIRE(traced.verdict == MeshPartition::Verdict::uncertified);
  REQUIRE(traced.failure.empty());
  REQUIRE_THROWS_WITH(map_tiles(traced, a, b, "{}"), Catch::Contains("not certified legal (it is uncertified)"));
  traced.verdict = MeshPartition::Verdict::illegal;
  REQUIRE_THROWS_WITH(map_tiles(traced, a, b, "{}"), Catch::Contains("(it is illegal)"));
  // The same partition, certified, maps.
  REQUIRE(certify_partition(traced, a, b).legal);
  REQUIRE(tile_map(a, b, pairs).map.cell_count() > 0);
}

TEST_CASE("each tile embedding goes through the validation layer before its overlay", "[tile_map]") {
  const Mesh a = read_mesh(test::shared_mesh("cgal/nefertiti.off")), b = read_mesh(test::shared_mesh("cgal/blob.off"));
  const FeaturePairs pairs = read_feature_pairs(test::fixture("partition/nefertiti_blob.pairs"));
  PartitionOptions partition_options;
  partition_options.validate = [&a, &b](const MeshPartition& p) { return certify_partition(p, a, b).failure; };
  const MeshPartition partition = partition_consistently(a, b, pairs, partition_options);
  REQUIRE(partition.legal());
  TileMapOptions options;
  std::size_t calls = 0;
  options.certify_embedding = [&calls](const Mesh& tile, const std::vector<Point_2>& uv) {
    ++calls;
    return certify_disk_embedding(tile, uv).failure;
  };
  const TileMapResult certified = map_tiles(partition, a, b, "{}", options);
  CHECK(certified.embeddings_certified == 2 * certified.tiles);
  CHECK(calls == 2 * certified.tiles);
  CHECK(certify_map(certified.map).valid);
  // The layer decides: a custom embedding it refuses falls back to the disk method,
  // and a disk map it refuses stops the map, naming the tile.
  options.embed = [](const TileEmbeddingInput& in) { return *in.boundary; };  // inner vertices at the origin
  options.certify_embedding = [](const Mesh&, const std::vector<Point_2>&) { return std::string("refused by the test"); };
  REQUIRE_THROWS_WITH(map_tiles(partition, a, b, "{}", options),
                      Catch::Contains("patch 0 on mesh A does not certify: refused by the test"));
}

TEST_CASE("tile maps take given path fractions: arc length reproduces the map, others move it, bad ones are refused",
          "[tile_map]") {
  const Mesh a = read_mesh(test::shared_mesh("cgal/sphere.off")), b = read_mesh(test::shared_mesh("cgal/ellipsoid.off"));
  const FeaturePairs pairs{{0, 0}, {10, 10}, {50, 50}, {100, 100}, {150, 150}};
  PartitionOptions partition_options;
  partition_options.validate = [&a, &b](const MeshPartition& p) { return certify_partition(p, a, b).failure; };
  const MeshPartition partition = partition_consistently(a, b, pairs, partition_options);
  REQUIRE(partition.legal());
  PathFractions fractions;
  for (int side = 0; side < 2; ++side)
    for (const std::vector<std::uint32_t>& chain : partition.side[side].path_vertices)
      fractions[static_cast<std::size_t>(side)].push_back(arc_fractions(partition.side[side].refined, chain));
  TileMapOptions options;
  options.path_fractions = &fractions;
  const std::string reference = format_map(map_tiles(partition, a, b, "{}").map);
  CHECK(format_map(map_tiles(partition, a, b, "{}", options).map) == reference);
  // Squeezing A's path vertices towards the start of their paths changes the boundary
  // correspondence, and the map still certifies.
  PathFractions squeezed = fractions;
  std::size_t moved = 0;
  for (std::vector<double>& s : squeezed[0])
    for (std::size_t k = 1; k + 1 < s.size(); ++k, ++moved) s[k] = s[k] * s[k];
  REQUIRE(moved > 0);
  options.path_fractions = &squeezed;
  const TileMapResult other = map_tiles(partition, a, b, "{}", options);
  CHECK(format_map(other.map) != reference);
  CHECK(certify_map(other.map).valid);
  // Fractions out of order, not ending at exactly 1, or one too few are refused.
  PathFractions bad = fractions;
  std::vector<double>& s = bad[1].front();
  REQUIRE(s.size() >= 3);
  std::swap(s[1], s[2]);
  options.path_fractions = &bad;
  REQUIRE_THROWS_WITH(map_tiles(partition, a, b, "{}", options), Catch::Contains("do not increase"));
  bad = fractions;
  bad[1].front().back() = std::nextafter(1.0, 0.0);
  REQUIRE_THROWS_WITH(map_tiles(partition, a, b, "{}", options), Catch::Contains("exactly 0 to exactly 1"));
  bad = fractions;
  bad[0].back().pop_back();
  REQUIRE_THROWS_WITH(map_tiles(partition, a, b, "{}", options), Catch::Contains("fractions"));
}

TEST_CASE("tile maps certify on shared pairs: genus 0, genus 1, genus 2, boundary", "[tile_map]") {
  const std::string s = "surface-maps-via-adaptive-triangulations/", h = "HomologyInference/";
  SECTION("hands (genus 0, 5 landmarks)") {
    check_pair(test::shared_mesh(s + "hand/hand_plain.obj"), test::shared_mesh(s + "hand/hand_vulcan.obj"),
               landmarks(s + "hand/hand_plain.pinned", s + "hand/hand_vulcan_0.pinned"));
  }
  SECTION("bob and donut (genus 1, 9 landmarks)") {
    check_pair(test::shared_mesh(h + "bob_tri.obj"), test::shared_mesh(h + "donut.obj"),
               landmarks(h + "bob_tri_donut.pinned", h + "donut_bob.pinned"));
  }
  SECTION("round and blocky double torus (genus 2, recorded features)") {
    check_pair(test::shared_mesh(h + "double_torus_round_iso.obj"), test::shared_mesh(h + "double_torus_blocky.obj"),
               read_feature_pairs(test::fixture("partition/double_torus_round_blocky.pairs")));
  }
  SECTION("nefertiti and blob (one boundary loop each, features on the boundary)") {
    check_pair(test::shared_mesh("cgal/nefertiti.off"), test::shared_mesh("cgal/blob.off"),
               read_feature_pairs(test::fixture("partition/nefertiti_blob.pairs")));
  }
}

}  // namespace ism
