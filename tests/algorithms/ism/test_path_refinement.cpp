// Paths carried through vertex splits (algorithms/ism/path_refinement.h). Unmoved
// paths come back exactly as traced (test_constrained_simplification checks that on
// every shared landmark pair); here a path is moved across one face at a coarse level,
// as crossing will move it, and carried to full resolution, where the exact partition
// certificate must find the moved partition legal on the refined mesh.
#include <catch2/catch.hpp>

#include "algorithms/ism/constrained_simplification.h"
#include "algorithms/ism/path_refinement.h"
#include "algorithms/partition/consistent_partition.h"
#include "algorithms/partition/feature_input.h"
#include "tests/test_paths.h"
#include "validation/partition_certificate.h"

namespace ism {
namespace {

// Path k's edge (a, b) at chain index i moves over the face (a, b, w) on its other side,
// w inside that face's patch: the path runs a -> w -> b and the face changes patch.
// False when no such face is across that edge.
bool push_across(const MeshLevel& level, const ConstrainedSimplification& s, LevelPartition& p, std::size_t k,
                 std::size_t i) {
  const std::uint32_t a = p.paths[k][i], b = p.paths[k][i + 1];
  std::vector<std::uint32_t> faces;
  for (const std::uint32_t f : level.incident_faces(a)) {
    const FaceCorners& c = level.faces()[f];
    if (c[0] == b || c[1] == b || c[2] == b) faces.push_back(f);
  }
  if (faces.size() != 2) return false;
  for (int side = 0; side < 2; ++side) {
    const std::uint32_t f = faces[side];
    const FaceCorners& c = level.faces()[f];
    const std::uint32_t w = c[0] != a && c[0] != b ? c[0] : c[1] != a && c[1] != b ? c[1] : c[2];
    if (p.vertex_path[w] >= 0 || s.vertex_feature[w] >= 0) continue;
    p.paths[k].insert(p.paths[k].begin() + static_cast<std::ptrdiff_t>(i + 1), w);
    p.vertex_path[w] = static_cast<int>(k);
    p.face_patch[f] = p.face_patch[faces[1 - side]];
    return true;
  }
  return false;
}

}  // namespace

TEST_CASE("a path pushed across a face at a coarse level is carried to a legal refined partition",
          "[algorithms][ism][simplification]") {
  const Mesh a = read_mesh(test::shared_mesh("cgal/sphere.off"));
  const Mesh b = read_mesh(test::shared_mesh("cgal/ellipsoid.off"));
  FeaturePairs pairs;
  for (std::uint32_t i = 0; i < 6; ++i) pairs.push_back({i * 19 % 162, i * 19 % 162});
  PartitionOptions options;
  options.validate = [&a, &b](const MeshPartition& p) { return certify_partition(p, a, b).failure; };
  const MeshPartition partition = partition_consistently(a, b, pairs, options);
  REQUIRE(partition.legal());
  const ConstrainedSimplification s = simplify_to_base(partition, 0);
  REQUIRE(s.reached_base);
  const std::size_t n = s.pm.points.size(), splits = s.pm.collapses.size();
  const OriginalPaths original = original_paths(partition.side[0].path_vertices, n);
  std::size_t moved = 0, refused = 0;
  // A push on each path in turn, each time from the level a third of the way up.
  for (std::size_t k = 0; k < partition.side[0].path_vertices.size(); ++k) {
    LevelPartition carried = base_level_partition(partition.side[0].path_vertices, s.face_patch, n);
    MeshLevel level = level_after(s.pm, splits);
    std::size_t next = splits;
    bool ok = true;
    for (; next > 2 * splits / 3; --next) {
      level.split(s.pm.collapses[next - 1]);
      REQUIRE(carry_through_split(level, s.pm.collapses[next - 1], original, carried));
    }
    bool pushed = false;
    for (std::size_t i = 0; i + 1 < carried.paths[k].size() && !pushed; ++i) pushed = push_across(level, s, carried, k, i);
    if (!pushed) continue;
    for (; next > 0 && ok; --next) {
      level.split(s.pm.collapses[next - 1]);
      ok = carry_through_split(level, s.pm.collapses[next - 1], original, carried);
    }
    if (!ok) {
      ++refused;
      continue;
    }
    ++moved;
    INFO("path " << k);
    CHECK(carried.paths[k] != partition.side[0].path_vertices[k]);  // it did move
    MeshPartition moved_partition = partition;
    moved_partition.side[0].path_vertices = carried.paths;
    moved_partition.side[0].face_patch = carried.face_patch;
    const PartitionCertificate certificate = certify_partition(moved_partition, a, b);
    INFO(certificate.failure);
    CHECK(certificate.legal);
  }
  INFO(refused << " pushes refused by a later split");
  CHECK(moved >= partition.side[0].path_vertices.size() / 2);
}

}  // namespace ism
