// The map certificate accepts valid maps (identity maps of real meshes, an exact
// overlay of two triangulations of the square, a cell of area ~1e-30) and rejects
// every corrupted map with the right check named.
//
// The overlay comes from tests/brute_force_overlay.h (exact clipping, independent of
// ISM's overlay code).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <random>

#include "algorithms/partition/feature_input.h"
#include "algorithms/pipeline/map_pipeline.h"
#include "kernel/io/read_mesh.h"
#include "kernel/mesh_hash.h"
#include "kernel/thread_limit.h"
#include "tests/brute_force_overlay.h"
#include "tests/test_paths.h"
#include "validation/map_certificate.h"

namespace {

using ism::test::embed;
using ism::test::identity_map;
using ism::test::overlay_map;
using ism::Exact_rational;
using ism::InterSurfaceMap;
using ism::MapCheck;
using ism::MapPlace;
using ism::Point_3;
using ism::Triangle;

// One triangle A against a triangulation B of it with two inner vertices P, Q that,
// placed in A, make cell (c2, P, Q) of area ~1.6e-30: det = 2^-24 * 2^-75. Lowering
// Q's middle weight by one ulp makes it exactly degenerate.
InterSurfaceMap sliver_map() {
  InterSurfaceMap map;
  embed(map.mesh_a, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}});
  embed(map.mesh_b, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.2, 0.6, 0}, {0.3, 0.4, 0}},
        {{2, 0, 3}, {2, 3, 4}, {2, 4, 1}, {0, 4, 3}, {0, 1, 4}});
  for (std::uint32_t v = 0; v < 3; ++v) map.nodes.push_back({MapPlace::vertex(v), MapPlace::vertex(v)});
  const double p = std::ldexp(1.0, -24), q = std::ldexp(1.0, -23);
  map.nodes.push_back({MapPlace::face(0, p, p, 1), MapPlace::vertex(3)});
  map.nodes.push_back({MapPlace::face(0, q, q + std::ldexp(1.0, -75), 1), MapPlace::vertex(4)});
  for (std::uint32_t g = 0; g < 5; ++g) {
    const Triangle& t = map.mesh_b.triangles[g];
    map.add_cell(0, g, {t[0], t[1], t[2]});
  }
  return map;
}

ism::MapCertificate certify(const InterSurfaceMap& map) { return ism::certify_map(map); }

// Mutations: each returns false when the map offers nothing to mutate.
void flip_cell(InterSurfaceMap& map, std::size_t c) {
  std::reverse(map.cell_nodes.begin() + map.cell_offsets[c], map.cell_nodes.begin() + map.cell_offsets[c + 1]);
}

void delete_cell(InterSurfaceMap& map, std::size_t c) {
  const std::uint32_t b = map.cell_offsets[c], e = map.cell_offsets[c + 1];
  map.cell_nodes.erase(map.cell_nodes.begin() + b, map.cell_nodes.begin() + e);
  map.cell_offsets.erase(map.cell_offsets.begin() + long(c) + 1);
  for (std::size_t i = c + 1; i < map.cell_offsets.size(); ++i) map.cell_offsets[i] -= e - b;
  map.cell_face_a.erase(map.cell_face_a.begin() + long(c));
  map.cell_face_b.erase(map.cell_face_b.begin() + long(c));
}

void duplicate_cell(InterSurfaceMap& map, std::size_t c) {
  const std::vector<std::uint32_t> nodes(map.cell_nodes.begin() + map.cell_offsets[c], map.cell_nodes.begin() + map.cell_offsets[c + 1]);
  map.add_cell(map.cell_face_a[c], map.cell_face_b[c], nodes);
}

// Moves node n's B-place (a face place) into a face of B adjacent to it.
void move_across_edge(InterSurfaceMap& map, std::uint32_t n) {
  MapPlace& place = map.nodes[n].on_b;
  const Triangle& t = map.mesh_b.triangles[place.ids[0]];
  for (std::uint32_t g = 0; g < map.mesh_b.triangles.size(); ++g) {
    if (g == place.ids[0]) continue;
    int shared = 0;
    for (std::uint32_t v : map.mesh_b.triangles[g]) shared += v == t[0] || v == t[1] || v == t[2];
    if (shared == 2) {
      place = MapPlace::face(g, 1, 2, 3);
      return;
    }
  }
  FAIL("no neighbouring face");
}

const InterSurfaceMap& overlay_7_5() {
  static const InterSurfaceMap map = overlay_map(5, 7);
  return map;
}

// The unit square as two triangular patches: features at the corners (nodes 0..3),
// paths along the four sides and the diagonal 0 - 3.
InterSurfaceMap square_with_two_patches() {
  InterSurfaceMap map = identity_map({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}, {{0, 1, 3}, {0, 3, 2}});
  map.has_partition = true;
  map.partition.feature_nodes = {0, 3, 1, 2};
  map.partition.paths = {{0, 2, {0, 1}}, {2, 1, {1, 3}}, {1, 3, {3, 2}}, {3, 0, {2, 0}}, {0, 1, {0, 3}}};
  map.partition.cell_patch = {0, 1};
  map.partition.patches = 2;
  return map;
}

}  // namespace

TEST_CASE("the check names come from one list", "[map_certificate]") {
  CHECK(std::string(ism::to_string(MapCheck::meshes)) == "meshes");
  CHECK(std::string(ism::to_string(MapCheck::vertex_location)) == "vertex_location");
  CHECK(std::string(ism::to_string(MapCheck::edge_crossings)) == "edge_crossings");
  CHECK(std::string(ism::to_string(MapCheck::partition)) == "partition");
  CHECK(!std::string(ism::describe(MapCheck::face_tiling)).empty());
}

TEST_CASE("identity maps of real meshes certify", "[map_certificate]") {
  for (const std::string& path : {std::string(ISM_TEST_DATA_DIR "/../../data/meshes/sphere.off"), ism::test::shared_mesh("cgal/elephant.off"),
                                  ism::test::shared_mesh("libigl-tutorial-data/camelhead.off")}) {
    INFO(path);
    const ism::TriangleSoup soup = ism::read_triangle_soup(path);
    const InterSurfaceMap map = identity_map(soup.points, soup.triangles);
    const ism::MapCertificate c = ism::certify_map(map, soup.points, soup.triangles, soup.points, soup.triangles);
    INFO(c.message);
    CHECK(c.valid);
    CHECK(c.cells == soup.triangles.size());
    CHECK(c.fan_triangles == soup.triangles.size());
    CHECK(c.faces_tiled == 2 * soup.triangles.size());
    CHECK(c.hash_a == ism::mesh_hash(soup.points, soup.triangles));
  }
}

TEST_CASE("the exact overlay of two square triangulations certifies", "[map_certificate]") {
  for (const auto& [n, m] : std::vector<std::pair<int, int>>{{1, 1}, {2, 3}, {5, 7}, {8, 5}, {6, 6}}) {
    INFO(n << " x " << m);
    const InterSurfaceMap map = overlay_map(n, m);
    const ism::MapCertificate c = certify(map);
    INFO(c.message);
    CHECK(c.valid);
    CHECK(c.cells == map.cell_count());
    if (n != m) CHECK(c.crossings > 0);
  }
}

TEST_CASE("wrong meshes and malformed places are named", "[map_certificate]") {
  InterSurfaceMap map = overlay_7_5();
  std::vector<Point_3> moved = map.mesh_b.points;
  moved[0] = Point_3(0, 0, 1);
  ism::MapCertificate c = ism::certify_map(map, map.mesh_a.points, map.mesh_a.triangles, moved, map.mesh_b.triangles);
  CHECK_FALSE(c.valid);
  CHECK(c.check == MapCheck::meshes);
  map.nodes[3].on_a.weights[0] = -1;
  if (map.nodes[3].on_a.kind == MapPlace::Kind::vertex) map.nodes[3].on_a = MapPlace::edge(0, 1, -1, 1);
  c = certify(map);
  CHECK(c.check == MapCheck::places);
  CHECK(c.node == 3);
}

TEST_CASE("a cell of area ~1e-30 certifies; one ulp less and it is degenerate", "[map_certificate]") {
  InterSurfaceMap map = sliver_map();
  ism::MapCertificate c = certify(map);
  INFO(c.message);
  CHECK(c.valid);
  double& w = map.nodes[4].on_a.weights[1];
  w = std::nextafter(w, 0.0);
  c = certify(map);
  CHECK_FALSE(c.valid);
  CHECK(c.check == MapCheck::cell_orientation);
  CHECK(c.cell == 1);
  CHECK(c.message.find("degenerate") != std::string::npos);
}

TEST_CASE("every mutated map is rejected with the right check", "[map_certificate]") {
  const InterSurfaceMap& base = overlay_7_5();
  REQUIRE(certify(base).valid);
  // Nodes to mutate: A vertices inside a B face; A edges with two crossings or more.
  std::vector<std::uint32_t> in_b_face;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> on_a_edge;
  for (std::uint32_t n = 0; n < base.nodes.size(); ++n) {
    const ism::MapNode& node = base.nodes[n];
    if (node.on_a.kind == MapPlace::Kind::vertex && node.on_b.kind == MapPlace::Kind::face) in_b_face.push_back(n);
    if (node.on_a.kind == MapPlace::Kind::edge && node.on_b.kind == MapPlace::Kind::edge)
      on_a_edge[std::minmax(node.on_a.ids[0], node.on_a.ids[1])].push_back(n);
  }
  std::vector<std::vector<std::uint32_t>> crowded;
  for (const auto& [edge, nodes] : on_a_edge)
    if (nodes.size() >= 2) crowded.push_back(nodes);
  REQUIRE(!in_b_face.empty());
  REQUIRE(!crowded.empty());

  struct Mutation {
    const char* name;
    MapCheck expected;
    std::function<void(InterSurfaceMap&, std::mt19937&)> apply;
  };
  const auto pick = [](std::size_t size, std::mt19937& rng) { return std::uniform_int_distribution<std::size_t>(0, size - 1)(rng); };
  const std::vector<Mutation> mutations{
      {"move a vertex across an edge", MapCheck::vertex_location,
       [&](InterSurfaceMap& m, std::mt19937& rng) { move_across_edge(m, in_b_face[pick(in_b_face.size(), rng)]); }},
      {"swap two crossings along an edge", MapCheck::edge_crossings,
       [&](InterSurfaceMap& m, std::mt19937& rng) {
         const std::vector<std::uint32_t>& nodes = crowded[pick(crowded.size(), rng)];
         const std::size_t i = pick(nodes.size(), rng), j = (i + 1 + pick(nodes.size() - 1, rng)) % nodes.size();
         std::swap(m.nodes[nodes[i]].on_a, m.nodes[nodes[j]].on_a);
       }},
      {"flip a cell", MapCheck::cell_orientation, [&](InterSurfaceMap& m, std::mt19937& rng) { flip_cell(m, pick(m.cell_count(), rng)); }},
      {"delete a cell", MapCheck::face_tiling, [&](InterSurfaceMap& m, std::mt19937& rng) { delete_cell(m, pick(m.cell_count(), rng)); }},
      {"duplicate a cell", MapCheck::face_tiling,
       [&](InterSurfaceMap& m, std::mt19937& rng) { duplicate_cell(m, pick(m.cell_count(), rng)); }},
  };
  std::size_t tried = 0, rejected_right = 0;
  for (const Mutation& mutation : mutations) {
    for (unsigned seed = 0; seed < 50; ++seed) {
      std::mt19937 rng(seed);
      InterSurfaceMap map = base;
      mutation.apply(map, rng);
      const ism::MapCertificate c = certify(map);
      INFO(mutation.name << ", seed " << seed << ": " << c.message);
      CHECK_FALSE(c.valid);
      CHECK(ism::to_string(c.check) == std::string(ism::to_string(mutation.expected)));
      ++tried;
      rejected_right += !c.valid && c.check == mutation.expected;
    }
  }
  // The one-ulp degeneration, over the sliver map's near-degenerate weights.
  for (unsigned seed = 0; seed < 50; ++seed) {
    InterSurfaceMap map = sliver_map();
    double& w = map.nodes[4].on_a.weights[1];
    w = std::nextafter(w, 0.0);
    std::mt19937 rng(seed);
    // Also permute the cells: the witness must not depend on their order.
    std::vector<std::size_t> order(map.cell_count());
    for (std::size_t c = 0; c < order.size(); ++c) order[c] = c;
    std::shuffle(order.begin(), order.end(), rng);
    InterSurfaceMap shuffled = map;
    shuffled.cell_offsets = {0};
    shuffled.cell_nodes.clear();
    shuffled.cell_face_a.clear();
    shuffled.cell_face_b.clear();
    for (std::size_t c : order)
      shuffled.add_cell(map.cell_face_a[c], map.cell_face_b[c],
                        std::vector<std::uint32_t>(map.cell_nodes.begin() + map.cell_offsets[c], map.cell_nodes.begin() + map.cell_offsets[c + 1]));
    const ism::MapCertificate c = certify(shuffled);
    CHECK(c.check == MapCheck::cell_orientation);
    ++tried;
    rejected_right += !c.valid && c.check == MapCheck::cell_orientation;
  }
  INFO("rejected with the right check: " << rejected_right << " / " << tried);
  CHECK(rejected_right == tried);
  WARN("map certificate mutations rejected with the right check: " << rejected_right << " / " << tried);
}

TEST_CASE("a gap or an overlap in a face is reported at that face", "[map_certificate]") {
  // The tiling decides sound faces through a hash table and looks for the witness only
  // when it finds a fault: a missing or doubled cell must still be found, and named at
  // the face of A that holds it (A's faces are tiled first, in order). A coarse grid
  // over a fine one, so that many cells lie wholly inside a face of A.
  const InterSurfaceMap base = overlay_map(3, 17);
  // Cells with every node inside their face of A: none of their edges lies on a side of
  // it, so only the pairing of inner edges can notice them missing.
  std::vector<std::size_t> inside;
  for (std::size_t c = 0; c < base.cell_count(); ++c) {
    bool all = true;
    for (std::uint32_t k = base.cell_offsets[c]; k < base.cell_offsets[c + 1]; ++k)
      all = all && base.nodes[base.cell_nodes[k]].on_a.kind == MapPlace::Kind::face;
    if (all) inside.push_back(c);
  }
  REQUIRE(inside.size() >= 20);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    const std::size_t c = trial % 2 == 0 && !inside.empty()
                              ? inside[std::uniform_int_distribution<std::size_t>(0, inside.size() - 1)(rng)]
                              : std::uniform_int_distribution<std::size_t>(0, base.cell_count() - 1)(rng);
    const auto face_a = static_cast<long long>(base.cell_face_a[c]);
    for (const bool doubled : {false, true}) {
      InterSurfaceMap map = base;
      if (doubled) duplicate_cell(map, c);
      else delete_cell(map, c);
      const ism::MapCertificate cert = certify(map);
      INFO((doubled ? "duplicated" : "deleted") << " cell " << c << ": " << cert.message);
      CHECK_FALSE(cert.valid);
      CHECK(cert.check == MapCheck::face_tiling);
      CHECK(cert.face == face_a);
      const bool named = doubled ? (cert.message.find("twice") != std::string::npos ||
                                    cert.message.find("more than") != std::string::npos ||
                                    cert.message.find("overlap") != std::string::npos)
                                 : (cert.message.find("gap") != std::string::npos ||
                                    cert.message.find("has no cell") != std::string::npos);
      CHECK(named);
    }
  }
}

TEST_CASE("local certification checks the cells of the given faces", "[map_certificate]") {
  InterSurfaceMap map = overlay_7_5();
  const std::uint32_t c = 17, f = map.cell_face_a[c];
  CHECK(ism::certify_faces(map, {f}).valid);
  flip_cell(map, c);
  const ism::MapCertificate local = ism::certify_faces(map, {f});
  CHECK(local.check == MapCheck::cell_orientation);
  CHECK(local.cell == c);
  // Faces of A far away do not see the flipped cell (its B face is not theirs either).
  const std::uint32_t far = f < 10 ? std::uint32_t(map.mesh_a.triangles.size() - 1) : 0;
  CHECK(ism::certify_faces(map, {far}).valid);
}

TEST_CASE("a stored partition is checked", "[map_certificate]") {
  // Two patches of the 1 x 1 overlay (the two triangles of the square) split along
  // the diagonal path from corner 0 to corner 3.
  InterSurfaceMap map = square_with_two_patches();
  ism::MapCertificate c = certify(map);
  INFO(c.message);
  CHECK(c.valid);
  CHECK(c.paths == 5);
  CHECK(c.patches == 2);
  map.partition.cell_patch = {0, 0};
  map.partition.patches = 1;
  c = certify(map);  // one patch, and its boundary runs through the path's middle
  CHECK(c.valid == false);
  CHECK(c.check == MapCheck::partition);
  map = square_with_two_patches();
  map.partition.paths[4] = {0, 1, {0, 1, 3}};
  c = certify(map);  // the diagonal's path runs along the boundary: cells across the diagonal differ
  CHECK(c.check == MapCheck::partition);
}

namespace {

// A tile map of a pair with boundary (nefertiti / blob: 5 features, boundary paths).
const InterSurfaceMap& tile_map_with_boundary() {
  static const InterSurfaceMap map = [] {
    const ism::Mesh a = ism::read_mesh(ism::test::shared_mesh("cgal/nefertiti.off"));
    const ism::Mesh b = ism::read_mesh(ism::test::shared_mesh("cgal/blob.off"));
    ism::MapPipelineOptions options;
    options.method = ism::MapMethod::kanai;
    return ism::compute_map(a, b, ism::read_feature_pairs(ism::test::fixture("partition/nefertiti_blob.pairs")), options).map;
  }();
  return map;
}

// Patch ids on the two sides of each path (-1: the mesh boundary), from the cells.
std::vector<std::array<long long, 2>> path_sides(const InterSurfaceMap& map) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> left;
  for (std::size_t c = 0; c < map.cell_count(); ++c) {
    const std::uint32_t b = map.cell_offsets[c], k = map.cell_offsets[c + 1] - b;
    for (std::uint32_t j = 0; j < k; ++j) left[{map.cell_nodes[b + j], map.cell_nodes[b + (j + 1) % k]}] = std::uint32_t(c);
  }
  std::vector<std::array<long long, 2>> out;
  for (const auto& path : map.partition.paths) {
    std::array<long long, 2> side{-1, -1};
    for (int s = 0; s < 2; ++s) {
      const auto it = s == 0 ? left.find({path.nodes[0], path.nodes[1]}) : left.find({path.nodes[1], path.nodes[0]});
      if (it != left.end()) side[s] = map.partition.cell_patch[it->second];
    }
    out.push_back(side);
  }
  return out;
}

// By node: whether a path passes it.
std::vector<std::uint8_t> nodes_on_paths(const InterSurfaceMap& map) {
  std::vector<std::uint8_t> on_path(map.nodes.size(), 0);
  for (const auto& path : map.partition.paths)
    for (const std::uint32_t n : path.nodes) on_path[n] = 1;
  return on_path;
}

// Patch `from` joins patch `into`; the last patch takes `from`'s id.
void merge_patches(InterSurfaceMap& map, std::uint32_t from, std::uint32_t into) {
  const std::uint32_t last = static_cast<std::uint32_t>(map.partition.patches - 1);
  for (std::uint32_t& q : map.partition.cell_patch) q = q == from ? into : q;
  for (std::uint32_t& q : map.partition.cell_patch) q = q == last ? from : q;
  --map.partition.patches;
}

}  // namespace

TEST_CASE("the partition check refuses what is not a layout of triangular patches", "[map_certificate]") {
  const InterSurfaceMap& base = tile_map_with_boundary();
  REQUIRE(base.has_partition);
  REQUIRE(certify(base).valid);
  const std::vector<std::array<long long, 2>> sides = path_sides(base);
  std::size_t boundary_path = sides.size(), inner_path = sides.size();
  for (std::size_t p = 0; p < sides.size(); ++p) {
    if (sides[p][1] < 0 && boundary_path == sides.size()) boundary_path = p;
    if (sides[p][0] >= 0 && sides[p][1] >= 0 && inner_path == sides.size()) inner_path = p;
  }
  REQUIRE(boundary_path < sides.size());
  REQUIRE(inner_path < sides.size());
  auto expect_partition_failure = [](const InterSurfaceMap& map, const std::string& why) {
    const ism::MapCertificate c = certify(map);
    INFO(c.message);
    CHECK_FALSE(c.valid);
    CHECK(c.check == MapCheck::partition);
    CHECK_THAT(c.message, Catch::Contains(why));
  };
  SECTION("a path along a boundary loop deleted") {
    InterSurfaceMap map = base;
    map.partition.paths.erase(map.partition.paths.begin() + static_cast<long>(boundary_path));
    expect_partition_failure(map, "lies on no path");
  }
  SECTION("an extra feature on no path") {
    InterSurfaceMap map = base;
    const std::vector<std::uint8_t> on_path = nodes_on_paths(map);
    const auto free_node = std::find(on_path.begin(), on_path.end(), 0);
    REQUIRE(free_node != on_path.end());
    map.partition.feature_nodes.push_back(static_cast<std::uint32_t>(free_node - on_path.begin()));
    expect_partition_failure(map, "is the end of no path");
  }
  SECTION("two patches merged into a four-sided one") {
    InterSurfaceMap map = base;
    const std::uint32_t into = static_cast<std::uint32_t>(sides[inner_path][0]);
    const std::uint32_t from = static_cast<std::uint32_t>(sides[inner_path][1]);
    map.partition.paths.erase(map.partition.paths.begin() + static_cast<long>(inner_path));
    merge_patches(map, from, into);
    expect_partition_failure(map, "path sides, a triangular patch by 3");
  }
  SECTION("a path with the same patch on both sides") {
    // A slit: a new feature at a free node next to a feature, joined to it by a
    // one-edge path. The patch stays connected and a disk, and the slit is no side.
    InterSurfaceMap map = base;
    const std::vector<std::uint8_t> on_path = nodes_on_paths(map);
    const std::uint32_t feature = map.partition.feature_nodes[0];
    std::uint32_t free_node = 0xffffffffu;
    for (std::size_t c = 0; c < map.cell_count() && free_node == 0xffffffffu; ++c) {
      const std::uint32_t b = map.cell_offsets[c], k = map.cell_offsets[c + 1] - b;
      for (std::uint32_t j = 0; j < k; ++j)
        if (map.cell_nodes[b + j] == feature && !on_path[map.cell_nodes[b + (j + 1) % k]]) {
          free_node = map.cell_nodes[b + (j + 1) % k];
          break;
        }
    }
    REQUIRE(free_node != 0xffffffffu);
    map.partition.feature_nodes.push_back(free_node);
    map.partition.paths.push_back({0, static_cast<std::uint32_t>(map.partition.feature_nodes.size() - 1), {feature, free_node}});
    expect_partition_failure(map, "on both sides");
  }
  SECTION("a patch with a hole (an annulus)") {
    // The cells around a node that no path comes near become a patch of their own,
    // bounded by one closed path from a new feature on their outer boundary: the rest of
    // the old patch is connected but an annulus, Euler characteristic 0.
    InterSurfaceMap map = base;
    std::vector<std::uint8_t> near_path = nodes_on_paths(map);
    for (int ring = 0; ring < 2; ++ring) {  // grow the marks by two rings of cells
      std::vector<std::uint8_t> grown = near_path;
      for (std::size_t c = 0; c < map.cell_count(); ++c) {
        bool touches = false;
        for (std::uint32_t k = map.cell_offsets[c]; k < map.cell_offsets[c + 1]; ++k) touches |= near_path[map.cell_nodes[k]] != 0;
        if (touches)
          for (std::uint32_t k = map.cell_offsets[c]; k < map.cell_offsets[c + 1]; ++k) grown[map.cell_nodes[k]] = 1;
      }
      near_path = grown;
    }
    const auto centre = std::find(near_path.begin(), near_path.end(), 0);
    REQUIRE(centre != near_path.end());
    const std::uint32_t n = static_cast<std::uint32_t>(centre - near_path.begin());
    // Each cell at n holds a chain of its other nodes from the one after n to the one
    // before it; the chains join into the island's boundary loop.
    std::map<std::uint32_t, std::vector<std::uint32_t>> chain_from;
    const std::uint32_t island = static_cast<std::uint32_t>(map.partition.patches);
    std::uint32_t old_patch = 0;
    for (std::size_t c = 0; c < map.cell_count(); ++c) {
      const std::uint32_t b = map.cell_offsets[c], k = map.cell_offsets[c + 1] - b;
      for (std::uint32_t j = 0; j < k; ++j) {
        if (map.cell_nodes[b + j] != n) continue;
        std::vector<std::uint32_t> chain;
        for (std::uint32_t i = 1; i < k; ++i) chain.push_back(map.cell_nodes[b + (j + i) % k]);
        chain_from[chain.front()] = chain;
        old_patch = map.partition.cell_patch[c];
        map.partition.cell_patch[c] = island;
      }
    }
    REQUIRE(chain_from.size() >= 3);
    std::vector<std::uint32_t> loop{chain_from.begin()->first};
    while (loop.size() == 1 || loop.back() != loop.front()) {
      const auto it = chain_from.find(loop.back());
      REQUIRE(it != chain_from.end());
      loop.insert(loop.end(), it->second.begin() + 1, it->second.end());
    }
    ++map.partition.patches;
    map.partition.feature_nodes.push_back(loop.front());
    const std::uint32_t f = static_cast<std::uint32_t>(map.partition.feature_nodes.size() - 1);
    map.partition.paths.push_back({f, f, loop});
    CHECK(old_patch < island);
    expect_partition_failure(map, "patch " + std::to_string(old_patch) + " has Euler characteristic 0, a disk has 1");
  }
  SECTION("a map built from features without its partition") {
    InterSurfaceMap map = base;
    map.has_partition = false;
    map.partition = {};
    expect_partition_failure(map, "features but stores no partition");
  }
}

TEST_CASE("given feature pairs are checked against the stored feature nodes", "[map_certificate]") {
  InterSurfaceMap map = square_with_two_patches();
  map.has_partition = false;
  ism::MapCertifyOptions options;
  options.features = {{0, 0}, {3, 3}};
  // No partition stored (a relaxed ism map): each pair is checked from the nodes.
  CHECK(ism::certify_map(map, options).features == 2);
  ism::MapCertifyOptions wrong;
  wrong.features = {{0, 0}, {3, 2}};
  CHECK_THAT(ism::certify_map(map, wrong).message, Catch::Contains("vertex 3 of A is not mapped to vertex 2 of B"));
  map = square_with_two_patches();
  ism::MapCertificate c = ism::certify_map(map, options);
  INFO(c.message);
  CHECK(c.valid);
  CHECK(c.features == 2);
  // A pair the map does not honour, with the node it names.
  options.features = {{0, 0}, {3, 2}};
  c = ism::certify_map(map, options);
  CHECK_FALSE(c.valid);
  CHECK(c.check == MapCheck::features);
  CHECK(c.node == 3);
  CHECK_THAT(c.message, Catch::Contains("feature 1 (vertex 3 of A, vertex 2 of B)"));
  // More pairs than the map has features.
  options.features = {{0, 0}, {3, 3}, {1, 1}, {2, 2}, {1, 2}};
  CHECK(ism::certify_map(map, options).check == MapCheck::features);
}

TEST_CASE("two threads report the same first witness as one", "[map_certificate]") {
  const ism::TriangleSoup soup = ism::read_triangle_soup(ism::test::shared_mesh("libigl-tutorial-data/camelhead.off"));
  InterSurfaceMap map = identity_map(soup.points, soup.triangles);
  REQUIRE(map.cell_count() > 16384);  // large enough to be split between threads
  const std::size_t late = map.cell_count() - 5, early = 7;
  flip_cell(map, late);
  for (int threads : {1, 2}) {
    ism::MapCertifyOptions options;
    options.threads = threads;
    ism::MapCertificate c = ism::certify_map(map, options);
    CHECK(c.check == MapCheck::cell_orientation);
    CHECK(c.cell == static_cast<long long>(late));
  }
  flip_cell(map, early);
  for (int threads : {1, 2}) {
    ism::MapCertifyOptions options;
    options.threads = threads;
    CHECK(ism::certify_map(map, options).cell == static_cast<long long>(early));
  }
}

TEST_CASE("two and three threads check the partition beside the other checks and report what one thread reports",
          "[map_certificate]") {
  // bob / donut's tile map (66 K cells, 9 landmarks): on two threads the partition's
  // checks run beside the others, as the team's side job; a failure of the others must still come first.
  const std::string dir = "HomologyInference/";
  const ism::Mesh a = ism::read_mesh(ism::test::shared_mesh(dir + "bob_tri.obj"));
  const ism::Mesh b = ism::read_mesh(ism::test::shared_mesh(dir + "donut.obj"));
  ism::MapPipelineOptions pipeline;
  pipeline.method = ism::MapMethod::kanai;
  const InterSurfaceMap map =
      ism::compute_map(a, b,
                       ism::pair_landmarks(ism::read_landmarks(ism::test::shared_mesh(dir + "bob_tri_donut.pinned")),
                                           ism::read_landmarks(ism::test::shared_mesh(dir + "donut_bob.pinned")),
                                           "donut_bob.pinned"),
                       pipeline)
          .map;
  REQUIRE(map.has_partition);
  REQUIRE(map.cell_count() > 16384);
  // Three threads even on two cores: one helper in the partition's check while the
  // other runs the passes from the start.
  struct ThreeThreads {
    ThreeThreads() { ism::set_thread_limit(3); }
    ~ThreeThreads() { ism::set_thread_limit(0); }
  } three_threads;
  const auto both_agree = [](const InterSurfaceMap& m) {
    ism::MapCertifyOptions options;
    options.threads = 1;
    const ism::MapCertificate one = ism::certify_map(m, options);
    for (const int threads : {2, 3}) {
      options.threads = threads;
      const ism::MapCertificate two = ism::certify_map(m, options);
      CHECK(one.valid == two.valid);
      CHECK(one.message == two.message);
      CHECK(one.cell == two.cell);
      CHECK(one.node == two.node);
      CHECK(one.paths == two.paths);
      CHECK(one.patches == two.patches);
      CHECK(one.fan_triangles == two.fan_triangles);
    }
    return one;
  };
  const ism::MapCertificate valid = both_agree(map);
  CHECK(valid.valid);
  CHECK(valid.patches == map.partition.patches);
  // The partition alone broken: a cell moved to another patch.
  InterSurfaceMap moved = map;
  moved.partition.cell_patch[1000] = (moved.partition.cell_patch[1000] + 1) % std::uint32_t(moved.partition.patches);
  const ism::MapCertificate partition_only = both_agree(moved);
  CHECK(partition_only.check == MapCheck::partition);
  CHECK(partition_only.paths == 0);  // counts of a failed partition are not reported
  // Both broken: the flipped cell (geometry) is the verdict, not the partition.
  flip_cell(moved, 20000);
  const ism::MapCertificate geometric = both_agree(moved);
  CHECK(geometric.check == MapCheck::cell_orientation);
  CHECK(geometric.cell == 20000);
  // A malformed place as well, checked while the partition's check runs: still first.
  moved.nodes[30000].on_b.weights[0] = -1;
  moved.nodes[30000].on_b.kind = ism::MapPlace::Kind::face;
  const ism::MapCertificate place = both_agree(moved);
  CHECK(place.check == MapCheck::places);
  CHECK(place.node == 30000);
}

TEST_CASE("two threads name the same mesh when both meshes are broken", "[map_certificate]") {
  // The two meshes' edge tables are built at once on two threads; the verdict must
  // still be A's, as on one thread.
  const ism::TriangleSoup soup = ism::read_triangle_soup(ism::test::shared_mesh("libigl-tutorial-data/camelhead.off"));
  InterSurfaceMap map = identity_map(soup.points, soup.triangles);
  REQUIRE(map.mesh_a.triangles.size() + map.mesh_b.triangles.size() >= 8192);  // enough work for two threads
  for (auto* mesh : {&map.mesh_a, &map.mesh_b}) {
    ism::Triangle& t = mesh->triangles[mesh == &map.mesh_a ? 5000 : 100];
    std::swap(t[0], t[1]);  // one face against its neighbours: not oriented
    mesh->hash = ism::mesh_hash(mesh->points, mesh->triangles);
  }
  for (int threads : {1, 2}) {
    ism::MapCertifyOptions options;
    options.threads = threads;
    const ism::MapCertificate c = ism::certify_map(map, options);
    CHECK_FALSE(c.valid);
    CHECK(c.check == MapCheck::meshes);
    CHECK(c.message.find(" of A ") != std::string::npos);
  }
}

TEST_CASE("a crossing seen from one face of its edge only is named", "[map_certificate]") {
  // The square's two triangles share the diagonal {0, 2}; node 4 sits on it and splits
  // triangle 0 into two cells, but triangle 1 stays one cell: a T-junction. Each face
  // is tiled on its own; the faces disagree on the crossings along the diagonal.
  const std::vector<Point_3> points{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const std::vector<Triangle> tris{{0, 1, 2}, {0, 2, 3}};
  InterSurfaceMap map;
  embed(map.mesh_a, points, tris);
  embed(map.mesh_b, points, tris);
  for (std::uint32_t v = 0; v < 4; ++v) map.nodes.push_back({MapPlace::vertex(v), MapPlace::vertex(v)});
  map.nodes.push_back({MapPlace::edge(0, 2, 1, 1), MapPlace::edge(0, 2, 1, 1)});
  map.add_cell(0, 0, {0, 1, 4});
  map.add_cell(0, 0, {1, 2, 4});
  map.add_cell(1, 1, {0, 2, 3});
  const ism::MapCertificate c = certify(map);
  INFO(c.message);
  CHECK(c.check == MapCheck::edge_crossings);
  CHECK(c.face == 1);
  CHECK(c.edge_v0 + c.edge_v1 == 2);
}
