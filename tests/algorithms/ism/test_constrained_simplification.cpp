// Constrained simplification (ISM 2004, slide 10): both partitioned meshes reach base
// meshes of identical connectivity (vertices = features, one face per patch), every
// removed vertex has a valid place on its coarser level, and undoing the collapses
// restores the refined meshes exactly.
#include <catch2/catch.hpp>

#include <algorithm>

#include "algorithms/ism/constrained_simplification.h"
#include "algorithms/ism/path_refinement.h"
#include "algorithms/partition/consistent_partition.h"
#include "algorithms/partition/feature_input.h"
#include "tests/test_paths.h"
#include "validation/partition_certificate.h"

namespace ism {
namespace {

MeshPartition partition(const Mesh& a, const Mesh& b, const FeaturePairs& pairs) {
  PartitionOptions options;
  options.validate = [&a, &b](const MeshPartition& p) { return certify_partition(p, a, b).failure; };
  MeshPartition p = partition_consistently(a, b, pairs, options);
  REQUIRE(p.legal());
  return p;
}

// Replays the collapses one by one, checking each recorded place against the level it
// refers to (a removed path vertex sits on an edge: one weight exactly 0), then splits
// back to full resolution.
void check_round_trip(const ConstrainedSimplification& s, const PartitionSide& side) {
  const Mesh& refined = side.refined;
  std::vector<char> inside_path(refined.number_of_vertices(), 0);
  for (const std::vector<std::uint32_t>& chain : side.path_vertices)
    for (std::size_t k = 1; k + 1 < chain.size(); ++k) inside_path[chain[k]] = 1;
  MeshLevel level(s.pm.faces, s.pm.points.size());
  std::size_t bad_places = 0, path_places_off_edge = 0;
  for (const VertexSplit& split : s.pm.collapses) {
    level.collapse(split);
    const auto* in_face = std::get_if<SurfacePoint::InFace>(&split.place.where);
    const bool ok = in_face && level.face_alive(static_cast<std::uint32_t>(in_face->face.idx())) &&
                    in_face->weights[0] >= 0 && in_face->weights[1] >= 0 && in_face->weights[2] >= 0 &&
                    in_face->weights[0] + in_face->weights[1] + in_face->weights[2] > 0;
    bad_places += !ok;
    if (ok && inside_path[split.removed])
      path_places_off_edge += std::count(in_face->weights.begin(), in_face->weights.end(), 0.0) != 1;
  }
  CHECK(bad_places == 0);
  CHECK(path_places_off_edge == 0);
  for (auto it = s.pm.collapses.rbegin(); it != s.pm.collapses.rend(); ++it) level.split(*it);
  // Bit for bit: the same faces with the same corner order, every vertex alive, and
  // the positions those of the refined mesh.
  const std::vector<Triangle> original = mesh_triangles(refined);
  REQUIRE(level.faces().size() == original.size());
  std::size_t differing = 0;
  for (std::size_t f = 0; f < original.size(); ++f) {
    const FaceCorners& c = level.faces()[f];
    differing += !(level.face_alive(static_cast<std::uint32_t>(f)) && c[0] == original[f][0] &&
                   c[1] == original[f][1] && c[2] == original[f][2]);
  }
  CHECK(differing == 0);
  CHECK(level.live_vertices() == refined.number_of_vertices());
  CHECK(s.pm.points == mesh_points(refined));
}

// From the base mesh, where each path is one edge between its features, the paths
// carried through every split come back as the partition traced them on the refined
// mesh, and so does every face's patch (algorithms/ism/path_refinement.h: what lets a
// path moved at a coarse level be followed down to full resolution).
void check_paths_carried(const ConstrainedSimplification& s, const PartitionSide& side) {
  const std::size_t n = s.pm.points.size();
  const OriginalPaths original = original_paths(side.path_vertices, n);
  LevelPartition carried = base_level_partition(side.path_vertices, s.face_patch, n);
  MeshLevel level = level_after(s.pm, s.pm.collapses.size());
  std::size_t refused = 0;
  for (auto it = s.pm.collapses.rbegin(); it != s.pm.collapses.rend(); ++it) {
    level.split(*it);
    refused += !carry_through_split(level, *it, original, carried);
  }
  CHECK(refused == 0);
  CHECK(carried.paths == side.path_vertices);
  CHECK(carried.face_patch == s.face_patch);
  CHECK(carried.vertex_path == original.vertex_path);
}

void check_pair(const Mesh& a, const Mesh& b, const FeaturePairs& pairs) {
  const MeshPartition p = partition(a, b, pairs);
  const ConstrainedSimplification sa = simplify_to_base(p, 0), sb = simplify_to_base(p, 1);
  INFO("features " << p.features << ", patches " << p.patches.size() << "; A: " << sa.strict_collapses << " strict + "
                   << sa.relaxed_collapses << " relaxed, " << sa.remaining_vertices << " left; B: " << sb.strict_collapses
                   << " strict + " << sb.relaxed_collapses << " relaxed, " << sb.remaining_vertices << " left; B rejections: link "
                   << sb.rejected.link_condition << ", flips " << sb.rejected.normal_flip << ", pinch " << sb.rejected.boundary_pinch);
  CHECK(sa.reached_base);
  CHECK(sb.reached_base);
  const auto base_a = base_faces_by_patch(sa, p.patches.size()), base_b = base_faces_by_patch(sb, p.patches.size());
  REQUIRE(base_a);
  REQUIRE(base_b);
  CHECK(*base_a == *base_b);
  // Most collapses keep every normal (the relaxed phase is for the last few).
  CHECK(sa.relaxed_collapses * 20 <= sa.strict_collapses + 20);
  CHECK(sb.relaxed_collapses * 20 <= sb.strict_collapses + 20);
  const MeshLevel coarse = level_after(sa.pm, sa.pm.collapses.size());
  CHECK(coarse.live_vertices() == p.features);
  CHECK(coarse.live_faces() == p.patches.size());
  check_round_trip(sa, p.side[0]);
  check_round_trip(sb, p.side[1]);
  check_paths_carried(sa, p.side[0]);
  check_paths_carried(sb, p.side[1]);
}

FeaturePairs landmark_pairs(const std::string& la, const std::string& lb) {
  return pair_landmarks(read_landmarks(test::shared_mesh(la)), read_landmarks(test::shared_mesh(lb)), lb);
}

}  // namespace

TEST_CASE("sphere and ellipsoid simplify to one base mesh and refine back exactly", "[algorithms][ism][simplification]") {
  const Mesh a = read_mesh(test::shared_mesh("cgal/sphere.off"));
  const Mesh b = read_mesh(test::shared_mesh("cgal/ellipsoid.off"));
  FeaturePairs pairs;
  for (std::uint32_t i = 0; i < 6; ++i) pairs.push_back({i * 19 % 162, i * 19 % 162});
  check_pair(a, b, pairs);
}

TEST_CASE("a pair with boundary simplifies along its boundary paths", "[algorithms][ism][simplification]") {
  const Mesh a = read_mesh(test::shared_mesh("cgal/nefertiti.off"));
  const Mesh b = read_mesh(test::shared_mesh("cgal/blob.off"));
  check_pair(a, b, read_feature_pairs(test::fixture("partition/nefertiti_blob.pairs")));
}

TEST_CASE("shared landmark pairs of genus 0 to 4 reach identical base meshes", "[algorithms][ism][simplification][shared]") {
  struct Pair {
    std::string a, b, la, lb;
  };
  const std::string s = "surface-maps-via-adaptive-triangulations/", h = "HomologyInference/";
  const std::vector<Pair> pairs{
      {s + "shrec/384.off", s + "shrec/398.off", s + "shrec/384.vts", s + "shrec/398.vts"},
      {h + "bob_tri.obj", h + "donut.obj", h + "bob_tri_donut.pinned", h + "donut_bob.pinned"},
      {h + "shrec07_105.off", h + "shrec07_108.off", h + "shrec07_105.vts", h + "shrec07_108.vts"},
      {h + "pyramid_frame_tri.obj", h + "eiffel_tower.obj", h + "pyramid_frame.pinned", h + "eiffel_tower.pinned"},
  };
  for (const Pair& pair : pairs) {
    INFO(pair.a << " / " << pair.b);
    const Mesh a = read_mesh(test::shared_mesh(pair.a)), b = read_mesh(test::shared_mesh(pair.b));
    check_pair(a, b, landmark_pairs(pair.la, pair.lb));
  }
}

}  // namespace ism
