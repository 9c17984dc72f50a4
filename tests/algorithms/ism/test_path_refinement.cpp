// Paths moved across faces and carried through vertex splits
// (algorithms/ism/path_refinement.h). Unmoved paths come back exactly as traced
// (test_constrained_simplification checks that on every shared landmark pair); here a
// push is undone exactly by its lift, and a path pushed across one face at a coarse
// level, as crossing will move it, is carried to full resolution, where the exact
// partition certificate must find the moved partition legal on the refined mesh.
#include <catch2/catch.hpp>

#include "algorithms/ism/constrained_simplification.h"
#include "algorithms/ism/path_refinement.h"
#include "algorithms/partition/consistent_partition.h"
#include "algorithms/partition/feature_input.h"
#include "tests/test_paths.h"
#include "validation/partition_certificate.h"

namespace ism {
namespace {

// The partition of the level `done` splits up from the base, carried from the base.
LevelPartition carried_to(const ConstrainedSimplification& s, const PartitionSide& side, const OriginalPaths& original,
                          MeshLevel& level, std::size_t done) {
  LevelPartition carried = base_level_partition(side.path_vertices, s.face_patch, s.pm.points.size());
  level = level_after(s.pm, s.pm.collapses.size());
  for (std::size_t k = 0; k < done; ++k) {
    const VertexSplit& split = s.pm.collapses[s.pm.collapses.size() - 1 - k];
    level.split(split);
    REQUIRE(carry_through_split(level, split, original, carried));
  }
  return carried;
}

bool same(const LevelPartition& x, const LevelPartition& y, const MeshLevel& level) {
  if (x.paths != y.paths || x.vertex_path != y.vertex_path) return false;
  for (const auto& [f, corners] : level.live_face_list()) {
    (void)corners;
    if (x.face_patch[f] != y.face_patch[f]) return false;
  }
  return true;
}

struct SpherePair {
  Mesh a = read_mesh(test::shared_mesh("cgal/sphere.off"));
  Mesh b = read_mesh(test::shared_mesh("cgal/ellipsoid.off"));
  MeshPartition partition;
  ConstrainedSimplification s;
  SpherePair() {
    FeaturePairs pairs;
    for (std::uint32_t i = 0; i < 6; ++i) pairs.push_back({i * 19 % 162, i * 19 % 162});
    PartitionOptions options;
    options.validate = [this](const MeshPartition& p) { return certify_partition(p, a, b).failure; };
    partition = partition_consistently(a, b, pairs, options);
    REQUIRE(partition.legal());
    s = simplify_to_base(partition, 0);
    REQUIRE(s.reached_base);
  }
};

}  // namespace

TEST_CASE("a push of a path across a face is undone by the lift at its new vertex", "[algorithms][ism][simplification]") {
  const SpherePair pair;
  const ConstrainedSimplification& s = pair.s;
  const OriginalPaths original = original_paths(pair.partition.side[0].path_vertices, s.pm.points.size());
  MeshLevel level = level_after(s.pm, 0);
  const LevelPartition before = carried_to(s, pair.partition.side[0], original, level, s.pm.collapses.size() / 3);
  std::size_t pushes = 0, refused = 0;
  for (std::size_t k = 0; k < before.paths.size(); ++k)
    for (std::size_t i = 0; i + 1 < before.paths[k].size(); ++i)
      for (const bool left : {true, false}) {
        LevelPartition p = before;
        if (!push_path(level, s.vertex_feature, k, i, left, p)) {
          ++refused;
          CHECK(same(p, before, level));  // a refused move changes nothing
          continue;
        }
        ++pushes;
        CHECK(p.paths[k].size() == before.paths[k].size() + 1);
        REQUIRE(lift_path(level, k, i + 1, p));
        CHECK(same(p, before, level));
      }
  INFO(refused << " refused");
  CHECK(pushes > 0);
  CHECK(refused > 0);  // edges whose faces' third corners lie on paths
}

TEST_CASE("a path pushed across a face at a coarse level is carried to a legal refined partition",
          "[algorithms][ism][simplification]") {
  const SpherePair pair;
  const MeshPartition& partition = pair.partition;
  const ConstrainedSimplification& s = pair.s;
  const Mesh &a = pair.a, &b = pair.b;
  const std::size_t splits = s.pm.collapses.size();
  const OriginalPaths original = original_paths(partition.side[0].path_vertices, s.pm.points.size());
  std::size_t moved = 0, refused = 0;
  // A push on each path in turn, each time from the level a third of the way up.
  for (std::size_t k = 0; k < partition.side[0].path_vertices.size(); ++k) {
    MeshLevel level = level_after(s.pm, 0);
    std::size_t next = 2 * splits / 3;  // collapses not yet undone
    LevelPartition carried = carried_to(s, partition.side[0], original, level, splits - next);
    bool ok = true;
    bool pushed = false;
    for (std::size_t i = 0; i + 1 < carried.paths[k].size() && !pushed; ++i)
      for (const bool left : {true, false})
        if (!pushed) pushed = push_path(level, s.vertex_feature, k, i, left, carried);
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
    // The splits keep the push's bend: no new place where the path runs around a face
    // (three consecutive vertices of it a face, drawn as a sliver on a chart's side);
    // only the face pushed over may be one.
    std::size_t around = 0;
    const std::vector<std::uint32_t>& chain = carried.paths[k];
    for (std::size_t i = 1; i + 1 < chain.size(); ++i)
      for (const std::uint32_t f : level.incident_faces(chain[i])) {
        const FaceCorners& c = level.faces()[f];
        const auto has = [&](std::uint32_t x) { return c[0] == x || c[1] == x || c[2] == x; };
        around += has(chain[i - 1]) && has(chain[i + 1]);
      }
    CHECK(around <= 1);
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
