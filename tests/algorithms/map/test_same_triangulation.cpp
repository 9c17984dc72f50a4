// match_regions (algorithms/map/same_triangulation.h) recognizes a triangulation in a
// renumbered copy, and refuses one flipped edge or one cut that only one side has;
// Kanai's tile maps use it to map a mesh and a rigid copy of it vertex to vertex, and
// ISM keeps that map when its stretch is lower than the optimized charts' map's.
#include <catch2/catch.hpp>

#include <cmath>
#include <numeric>
#include <random>

#include "algorithms/map/same_triangulation.h"
#include "algorithms/map/tile_map.h"
#include "algorithms/partition/consistent_partition.h"
#include "algorithms/partition/feature_input.h"
#include "algorithms/pipeline/map_pipeline.h"
#include "kernel/io/map_file.h"
#include "tests/mesh_builders.h"
#include "tests/test_paths.h"
#include "validation/map_certificate.h"
#include "validation/partition_certificate.h"

namespace ism {
namespace {

// The mesh's faces as a soup, vertices renumbered by `perm` (new index of vertex v),
// faces in reversed order and each started at another corner.
TriangleSoup renumbered(const Mesh& mesh, const std::vector<std::uint32_t>& perm) {
  TriangleSoup soup;
  soup.points.resize(mesh.number_of_vertices());
  for (Vertex_index v : mesh.vertices()) soup.points[perm[v.idx()]] = mesh.point(v);
  std::vector<Triangle> tris = mesh_triangles(mesh);
  std::reverse(tris.begin(), tris.end());
  for (std::size_t f = 0; f < tris.size(); ++f) {
    const Triangle& t = tris[f];
    const int r = static_cast<int>(f % 3);
    soup.triangles.push_back({perm[t[r]], perm[t[(r + 1) % 3]], perm[t[(r + 2) % 3]]});
  }
  return soup;
}

RegionContinues everywhere(const Mesh& mesh) {
  return [&mesh](Halfedge_index h) { return !mesh.is_border(mesh.opposite(h)); };
}

// The seed of b that corresponds to halfedge h of a under the renumbering.
Halfedge_index image(const Mesh& b, Vertex_index s, Vertex_index t, const std::vector<std::uint32_t>& perm) {
  return b.halfedge(Vertex_index(perm[s.idx()]), Vertex_index(perm[t.idx()]));
}

// Turned 0.7 rad about z and shifted, rounded to doubles: the same triangulation with
// every coordinate changed.
Mesh turned_copy(const Mesh& a) {
  Mesh b = a;
  const double c = std::cos(0.7), s = std::sin(0.7);
  for (Vertex_index v : b.vertices()) {
    const Point_3& p = a.point(v);
    b.point(v) = Point_3(c * p.x() - s * p.y() + 0.3, s * p.x() + c * p.y() - 0.1, p.z() + 0.2);
  }
  return b;
}

FeaturePairs double_torus_features() {
  FeaturePairs pairs;
  for (std::uint32_t v : {0u, 40u, 80u, 120u, 160u, 200u, 220u, 20u}) pairs.push_back({v, v});
  return pairs;
}

// The mesh with the edge between face 0 and the first face that shares an edge with it
// flipped: (p, q, r) and (q, p, s) become (r, p, s) and (s, q, r); faces keep their ids.
Mesh with_first_edge_flipped(const Mesh& a) {
  TriangleSoup soup;
  soup.points = mesh_points(a);
  soup.triangles = mesh_triangles(a);
  std::size_t f1 = 0;
  std::array<std::uint32_t, 4> quad{};
  for (std::size_t g = 1; g < soup.triangles.size() && f1 == 0; ++g)
    for (int i = 0; i < 3 && f1 == 0; ++i)
      for (int j = 0; j < 3 && f1 == 0; ++j) {
        const Triangle &s = soup.triangles[0], &t = soup.triangles[g];
        if (s[i] == t[(j + 1) % 3] && s[(i + 1) % 3] == t[j]) {
          f1 = g;
          quad = {s[i], s[(i + 1) % 3], s[(i + 2) % 3], t[(j + 2) % 3]};  // p, q, r, s
        }
      }
  REQUIRE(f1 > 0);
  soup.triangles[0] = {quad[2], quad[0], quad[3]};
  soup.triangles[f1] = {quad[3], quad[1], quad[2]};
  return build_mesh(soup);
}

}  // namespace

TEST_CASE("match_regions finds a renumbered copy's bijection and only that one", "[tile_map][same_triangulation]") {
  for (const std::string& file : {std::string("cgal/elephant.off"), std::string("cgal/double-torus-example.off")}) {
    INFO(file);
    const Mesh a = read_mesh(test::shared_mesh(file));
    std::vector<std::uint32_t> perm(a.number_of_vertices());
    std::iota(perm.begin(), perm.end(), 0u);
    std::mt19937 rng(7);
    std::shuffle(perm.begin(), perm.end(), rng);
    const Mesh b = build_mesh(renumbered(a, perm));
    const Halfedge_index seed = a.halfedge(*a.faces().begin());
    const auto match = match_regions(a, seed, everywhere(a), b, image(b, a.source(seed), a.target(seed), perm), everywhere(b));
    REQUIRE(match);
    CHECK(match->faces == a.number_of_faces());
    for (Vertex_index v : a.vertices()) REQUIRE(match->vertex_b[v.idx()] == static_cast<long>(perm[v.idx()]));
    // Seeded one corner off, the faces still match one to one but the vertices cannot.
    const Halfedge_index turned = image(b, a.target(seed), a.target(a.next(seed)), perm);
    CHECK_FALSE(match_regions(a, seed, everywhere(a), b, turned, everywhere(b)));
  }
}

TEST_CASE("match_regions refuses one flipped edge and a cut on one side only", "[tile_map][same_triangulation]") {
  const Mesh a = test::torus(12, 8);
  const Mesh flipped = with_first_edge_flipped(a);
  // Seeded far from the flip, on the face across the torus.
  const Face_index far(static_cast<std::uint32_t>(a.number_of_faces() / 2));
  const Halfedge_index seed = a.halfedge(far);
  const Halfedge_index same_seed = flipped.halfedge(a.source(seed), a.target(seed));
  REQUIRE(flipped.face(same_seed) == far);
  CHECK(match_regions(a, seed, everywhere(a), a, seed, everywhere(a)));
  CHECK_FALSE(match_regions(a, seed, everywhere(a), flipped, same_seed, everywhere(flipped)));
  // The same mesh, but one side's region stops at one more edge.
  const Edge_index cut = a.edge(a.halfedge(Face_index(0)));
  const RegionContinues with_cut = [&a, cut](Halfedge_index h) { return a.edge(h) != cut; };
  CHECK_FALSE(match_regions(a, seed, everywhere(a), a, seed, with_cut));
}

TEST_CASE("match_regions refuses a region whose faces match but whose vertices are glued differently",
          "[tile_map][same_triangulation]") {
  // The torus cut along ring 0 (its region stops at the ring's edges) against the
  // cylinder that the cut opens it into (ring 0 doubled): the same faces and
  // adjacencies, but the torus's ring vertices are corners on both sides of the cut.
  const int around = 12, tube = 8;
  const Mesh torus = test::torus(around, tube);
  TriangleSoup soup;
  soup.points = mesh_points(torus);
  soup.triangles = mesh_triangles(torus);
  for (int j = 0; j < tube; ++j) soup.points.push_back(torus.point(Vertex_index(static_cast<std::uint32_t>(j))));
  const auto ring0 = [&](std::uint32_t v) { return v < static_cast<std::uint32_t>(tube); };
  for (std::size_t f = 2 * static_cast<std::size_t>(tube) * (around - 1); f < soup.triangles.size(); ++f)
    for (Index& v : soup.triangles[f])
      if (ring0(v)) v += static_cast<Index>(around * tube);
  const Mesh cylinder = build_mesh(soup);
  const RegionContinues cut_at_ring0 = [&torus, &ring0](Halfedge_index h) {
    return !(ring0(torus.source(h).idx()) && ring0(torus.target(h).idx()));
  };
  const Halfedge_index seed = torus.halfedge(Face_index(0));
  const Halfedge_index same_seed = cylinder.halfedge(torus.source(seed), torus.target(seed));
  REQUIRE(cylinder.face(same_seed) == Face_index(0));
  CHECK_FALSE(match_regions(torus, seed, cut_at_ring0, cylinder, same_seed, everywhere(cylinder)));
  // The cylinder against itself matches.
  CHECK(match_regions(cylinder, same_seed, everywhere(cylinder), cylinder, same_seed, everywhere(cylinder)));
}

TEST_CASE("tile maps: a mesh and a rigid copy of it map vertex to vertex and certify", "[tile_map][same_triangulation]") {
  const Mesh a = read_mesh(test::shared_mesh("cgal/double-torus-example.off"));
  const Mesh b = turned_copy(a);
  const FeaturePairs pairs = double_torus_features();
  PartitionOptions options;
  options.validate = [&a, &b](const MeshPartition& p) { return certify_partition(p, a, b).failure; };
  const MeshPartition partition = partition_consistently(a, b, pairs, options);
  REQUIRE(partition.legal());
  const TileMapResult result = map_tiles(partition, a, b, "{}");
  CHECK(result.same_triangulation_tiles == partition.patches.size());
  const MapCertificate certificate = certify_map(result.map);
  INFO(certificate.message);
  REQUIRE(certificate.valid);
  // The overlay is the identity of every tile: no crossings, and every vertex of A is
  // the node of the same vertex of B.
  CHECK(result.crossings == 0);
  std::size_t vertex_nodes = 0;
  for (const MapNode& node : result.map.nodes) {
    if (node.on_a.kind != MapPlace::Kind::vertex) continue;
    ++vertex_nodes;
    REQUIRE(node.on_b.kind == MapPlace::Kind::vertex);
    REQUIRE(node.on_b.ids[0] == node.on_a.ids[0]);
  }
  CHECK(vertex_nodes == a.number_of_vertices());
  CHECK(format_map(map_tiles(partition, a, b, "{}").map) == format_map(result.map));
}

TEST_CASE("tile maps: a copy with one edge flipped draws the other patches once and certifies",
          "[tile_map][same_triangulation]") {
  // The patch holding the flip is embedded on each mesh, the others drawn once; the
  // paths beside the flipped patch are matched by index, and the map stays a bijection.
  const Mesh a = read_mesh(test::shared_mesh("cgal/sphere.off"));
  const Mesh b = turned_copy(with_first_edge_flipped(a));
  PartitionOptions options;
  options.validate = [&a, &b](const MeshPartition& p) { return certify_partition(p, a, b).failure; };
  const MeshPartition partition = partition_consistently(a, b, {{0, 0}, {10, 10}, {50, 50}, {100, 100}, {150, 150}}, options);
  REQUIRE(partition.legal());
  const std::vector<char> same = same_triangulation_patches(partition);
  const TileMapResult result = map_tiles(partition, a, b, "{}");
  CHECK(result.same_triangulation_tiles == static_cast<std::size_t>(std::count(same.begin(), same.end(), 1)));
  CHECK(result.same_triangulation_tiles > 0);
  CHECK(result.same_triangulation_tiles < partition.patches.size());
  CHECK(result.crossings > 0);
  const MapCertificate certificate = certify_map(result.map);
  INFO(certificate.message);
  CHECK(certificate.valid);
}

TEST_CASE("tile maps: meshes of different triangulations embed both tiles as before", "[tile_map][same_triangulation]") {
  const Mesh a = read_mesh(test::shared_mesh("cgal/sphere.off")), b = read_mesh(test::shared_mesh("cgal/ellipsoid.off"));
  PartitionOptions options;
  options.validate = [&a, &b](const MeshPartition& p) { return certify_partition(p, a, b).failure; };
  const MeshPartition partition = partition_consistently(a, b, {{0, 0}, {10, 10}, {50, 50}, {100, 100}, {150, 150}}, options);
  REQUIRE(partition.legal());
  const TileMapResult result = map_tiles(partition, a, b, "{}");
  CHECK(result.same_triangulation_tiles == 0);
  CHECK(result.crossings > 0);
  CHECK(certify_map(result.map).valid);
}

TEST_CASE("ISM on a rigid copy keeps the given correspondence, on other pairs its own map",
          "[ism][same_triangulation]") {
  const Mesh a = read_mesh(test::shared_mesh("cgal/double-torus-example.off"));
  const Mesh b = turned_copy(a);
  MapPipelineOptions options;
  options.method = MapMethod::ism;
  const MapPipelineResult copy = compute_map(a, b, double_torus_features(), options);
  REQUIRE(copy.ism);
  REQUIRE(copy.certificate.valid);
  // The optimized charts' map is close to the identity but not it; the given one is.
  CHECK(copy.ism->kept_same_triangulation);
  CHECK(copy.ism->stretch_same_triangulation < copy.ism->stretch_optimized_map);
  CHECK(copy.ism->stretch_same_triangulation == Approx(1).margin(1e-9));
  CHECK(copy.map.options_json.find("\"correspondence\":\"same triangulation\"") != std::string::npos);
  CHECK(copy.crossings == 0);
  for (const MapNode& node : copy.map.nodes)
    if (node.on_a.kind == MapPlace::Kind::vertex) REQUIRE((node.on_b.kind == MapPlace::Kind::vertex && node.on_b.ids[0] == node.on_a.ids[0]));
  // Different meshes: not tried, the optimized map stands.
  const Mesh n = read_mesh(test::shared_mesh("cgal/nefertiti.off")), blob = read_mesh(test::shared_mesh("cgal/blob.off"));
  const MapPipelineResult other = compute_map(n, blob, read_feature_pairs(test::fixture("partition/nefertiti_blob.pairs")), options);
  REQUIRE(other.ism);
  CHECK(std::isnan(other.ism->stretch_same_triangulation));
  CHECK_FALSE(other.ism->kept_same_triangulation);
  CHECK(other.map.options_json.find("correspondence") == std::string::npos);
}

}  // namespace ism
