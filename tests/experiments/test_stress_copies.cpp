// The stress suite's inputs (experiments/stress): each copy is what it claims to be
// (rigid: every distance kept and orientation preserved; noised: only normal moves of
// bounded size, deterministic; remeshed and decimated: same genus, new connectivity),
// the automatic features are distinct vertices in farthest-point order, and a ground
// truth file reads back bit-identical and refuses what is not one.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "algorithms/geodesic/steiner_graph.h"
#include "experiments/stress/closest_point_truth.h"
#include "experiments/stress/feature_choice.h"
#include "experiments/stress/ground_truth.h"
#include "experiments/stress/stress_copies.h"
#include "kernel/error.h"
#include "kernel/topology.h"
#include "tests/mesh_builders.h"

namespace ism {
namespace {

using namespace ism::experiments;

double length(const Mesh& mesh, Edge_index e) {
  return std::sqrt(CGAL::squared_distance(mesh.point(mesh.vertex(e, 0)), mesh.point(mesh.vertex(e, 1))));
}

// Six times the signed volume enclosed by a closed mesh.
double signed_volume(const Mesh& mesh) {
  double volume = 0;
  for (Face_index f : mesh.faces()) {
    const auto c = face_corners(f, mesh);
    const Vector_3 a = mesh.point(c[0]) - CGAL::ORIGIN, b = mesh.point(c[1]) - CGAL::ORIGIN, d = mesh.point(c[2]) - CGAL::ORIGIN;
    volume += a * CGAL::cross_product(b, d);
  }
  return volume;
}

TEST_CASE("a rigid copy keeps every edge length and the orientation, and moves the mesh", "[stress]") {
  const Mesh a = test::torus(24, 12);
  const Mesh b = rigidly_moved(a);
  REQUIRE(b.number_of_vertices() == a.number_of_vertices());
  for (Edge_index e : a.edges()) CHECK(length(b, e) == Approx(length(a, e)).epsilon(1e-12));
  CHECK(signed_volume(b) == Approx(signed_volume(a)).epsilon(1e-9));
  CHECK(CGAL::squared_distance(a.point(Vertex_index(0)), b.point(Vertex_index(0))) > 1.0);
}

TEST_CASE("a noised copy moves vertices along their normals by at most the amplitude, the same way each time",
          "[stress]") {
  const Mesh a = test::torus(24, 12);
  const double amplitude = 0.2 * mean_edge_length(a);
  const Mesh b = noised(a, amplitude, 1), again = noised(a, amplitude, 1), other = noised(a, amplitude, 2);
  std::size_t moved = 0;
  for (Vertex_index v : a.vertices()) {
    const Vector_3 d = b.point(v) - a.point(v);
    CHECK(std::sqrt(d.squared_length()) <= amplitude * (1 + 1e-12));
    moved += d.squared_length() > 0;
    CHECK(b.point(v) == again.point(v));
    // Along the normal: perpendicular to the vertex's ring of edges, up to the ring's curvature.
    for (Halfedge_index h : CGAL::halfedges_around_source(v, a)) {
      const Vector_3 edge = a.point(a.target(h)) - a.point(v);
      CHECK(std::abs(d * edge) <= 0.5 * std::sqrt(d.squared_length() * edge.squared_length()));
    }
  }
  CHECK(moved == a.number_of_vertices());
  CHECK(other.point(Vertex_index(0)) != b.point(Vertex_index(0)));
}

TEST_CASE("remeshed and decimated copies keep the genus and change the connectivity", "[stress]") {
  const Mesh a = test::torus(40, 20);
  const Mesh remeshed = isotropically_remeshed(a, 1.5 * mean_edge_length(a));
  CHECK(genus(remeshed) == 1);
  CHECK(remeshed.number_of_faces() < a.number_of_faces());
  const Mesh fewer = decimated(a, a.number_of_edges() / 2);
  CHECK(genus(fewer) == 1);
  CHECK(fewer.number_of_edges() < a.number_of_edges() / 2 + 3);
  CHECK(fewer.number_of_vertices() == fewer.vertices().size());  // compact after collect_garbage
  // Closest-point truth: every true partner lies on the other surface, so it is no
  // farther than the nearest vertex.
  const GroundTruth truth = closest_point_truth(a, fewer);
  REQUIRE(truth.a_to_b.size() == a.number_of_vertices());
  REQUIRE(truth.b_to_a.size() == fewer.number_of_vertices());
  for (Vertex_index v : a.vertices()) {
    double nearest = HUGE_VAL;
    for (Vertex_index w : fewer.vertices()) nearest = std::min(nearest, CGAL::squared_distance(a.point(v), fewer.point(w)));
    CHECK(CGAL::squared_distance(a.point(v), truth.a_to_b[v.idx()]) <= nearest);
  }
}

TEST_CASE("automatic features: 2 g + 4 distinct vertices in farthest-point order, partners by the truth", "[stress]") {
  const Mesh a = test::torus(24, 12);
  CHECK(stress_feature_count(genus(a)) == 6);
  const std::vector<std::uint32_t> chosen = farthest_point_vertices(a, 6);
  REQUIRE(chosen.size() == 6);
  CHECK(std::set<std::uint32_t>(chosen.begin(), chosen.end()).size() == 6);
  CHECK(chosen[0] != 0);
  // A rigid copy keeps the vertex order, so each feature's partner is the same vertex.
  const Mesh b = rigidly_moved(a);
  const FeaturePairs pairs = stress_features(a, b, same_vertex_truth(a, b));
  REQUIRE(pairs.size() == 6);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    CHECK(pairs[i].first == chosen[i]);
    CHECK(pairs[i].second == chosen[i]);
  }
  CHECK_THROWS_AS(farthest_point_vertices(a, a.number_of_vertices() + 1), PreconditionError);
}

TEST_CASE("a ground truth file reads back bit-identical and refuses what is not one", "[stress]") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "ism_test_stress_truth";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "t.truth").string();
  GroundTruth truth{{Point_3(0.1, 1.0 / 3, -2e-310), Point_3(1e300, -0.0, 5)}, {Point_3(std::nextafter(1.0, 2.0), 0, 0)}};
  write_ground_truth(path, truth, {"a test"});
  const GroundTruth back = read_ground_truth(path, 2, 1);
  CHECK(back.a_to_b == truth.a_to_b);
  CHECK(back.b_to_a == truth.b_to_a);
  CHECK_THROWS_WITH(read_ground_truth(path, 3, 1), Catch::Contains("is for meshes of 2 and 1 vertices"));
  const auto write = [&](const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
  };
  write("ism-ground-truth 1 1 1\n0 0 0\n");
  CHECK_THROWS_WITH(read_ground_truth(path, 1, 1), Catch::Contains("ends after 1 of 2 points"));
  write("ism-ground-truth 1 1 1\n0 0 0\n0 nan 0\n");
  CHECK_THROWS_WITH(read_ground_truth(path, 1, 1), Catch::Contains("line 3"));
  write("ism-ground-truth 1 1 1\n0 0 0\n0 0 0\n1 1 1\n");
  CHECK_THROWS_WITH(read_ground_truth(path, 1, 1), Catch::Contains("more points than NA + NB"));
  write("ism-ground-truth 1 0 1\n0 0 0\n");
  CHECK(read_ground_truth(path, 0, 1).b_to_a.size() == 1);  // an empty mesh side is still a truth
  write("ism-ground-truth 1 1 1\n0 0 0 0\n0 0 0\n");
  CHECK_THROWS_WITH(read_ground_truth(path, 1, 1), Catch::Contains("want 'x y z'"));
  write("v 0 0 0\n");
  CHECK_THROWS_WITH(read_ground_truth(path, 1, 1), Catch::Contains("is not a ground truth file"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ism
