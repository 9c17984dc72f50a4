// The halfedge mesh keeps the soup's numbering, and surface points evaluate exactly.
#include <catch2/catch.hpp>

#include <CGAL/boost/graph/helpers.h>
#include <cmath>

#include "kernel/error.h"
#include "kernel/io/read_mesh.h"
#include "kernel/mesh.h"
#include "kernel/surface_point.h"
#include "kernel/topology.h"
#include "tests/test_paths.h"

namespace {

using ism::Exact_point_3;
using ism::Mesh;
using ism::SurfacePoint;

bool same_cycle(const std::array<ism::Vertex_index, 3>& corners, const ism::Triangle& t) {
  for (int shift = 0; shift < 3; ++shift) {
    bool equal = true;
    for (int k = 0; k < 3; ++k) equal = equal && corners[(k + shift) % 3].idx() == t[k];
    if (equal) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("build_mesh keeps vertex and face numbering on real meshes", "[kernel][mesh][shared]") {
  for (const char* file : {"cgal/sphere.off", "cgal/head.off", "cgal/pipe.off", "cgal/3torus.off",
                           "libigl-tutorial-data/fertility.off", "HomologyInference/eiffel_tower.obj"}) {
    INFO(file);
    const ism::TriangleSoup soup = ism::read_triangle_soup(ism::test::shared_mesh(file));
    const Mesh mesh = ism::build_mesh(soup);
    REQUIRE(mesh.number_of_vertices() == soup.points.size());
    REQUIRE(mesh.number_of_faces() == soup.triangles.size());
    CHECK(CGAL::is_valid_polygon_mesh(mesh));
    for (ism::Vertex_index v : mesh.vertices()) CHECK(mesh.point(v) == soup.points[v.idx()]);
    bool all_same = true;
    for (ism::Face_index f : mesh.faces()) all_same = all_same && same_cycle(ism::face_corners(f, mesh), soup.triangles[f.idx()]);
    CHECK(all_same);
    const auto t = ism::analyze_topology(soup);
    CHECK(ism::euler_characteristic(mesh) == t.euler_characteristic);
  }
}

TEST_CASE("read_mesh refuses what a halfedge mesh cannot hold", "[kernel][mesh]") {
  for (const char* file : {"non_manifold_edge.obj", "non_manifold_vertex.obj", "inconsistent_orientation.obj",
                           "moebius.obj", "duplicate_face.obj"}) {
    INFO(file);
    CHECK_THROWS_AS(ism::read_mesh(ism::test::fixture(std::string("topology/") + file)), ism::InputError);
  }
  CHECK_NOTHROW(ism::read_mesh(ism::test::fixture("topology/cube_relative_quads.obj")));
}

TEST_CASE("surface points evaluate exactly", "[kernel][surface_point]") {
  const Mesh mesh = ism::read_mesh(ism::test::fixture("topology/cube_relative_quads.obj"));
  const ism::Face_index f(0);
  const auto corners = ism::face_corners(f, mesh);
  const auto p0 = Exact_point_3(mesh.point(corners[0]).x(), mesh.point(corners[0]).y(), mesh.point(corners[0]).z());
  const auto p1 = Exact_point_3(mesh.point(corners[1]).x(), mesh.point(corners[1]).y(), mesh.point(corners[1]).z());
  const auto p2 = Exact_point_3(mesh.point(corners[2]).x(), mesh.point(corners[2]).y(), mesh.point(corners[2]).z());
  const Exact_point_3 centroid = CGAL::centroid(p0, p1, p2);

  // Homogeneous weights: (1, 1, 1) and (3, 3, 3) are the same point, exactly.
  CHECK(ism::exact_position_3(SurfacePoint::in_face(f, 1, 1, 1), mesh) == centroid);
  CHECK(ism::exact_position_3(SurfacePoint::in_face(f, 3, 3, 3), mesh) == centroid);
  // Weights 0.1 each do not sum to one in double, but the point is still the centroid.
  CHECK(ism::exact_position_3(SurfacePoint::in_face(f, 0.1, 0.1, 0.1), mesh) == centroid);
  // An exact rational weight of 1/3 is not a double, and still exact.
  const ism::Exact_rational third = ism::Exact_rational(1) / 3;
  CHECK(ism::exact_position_3(ism::ExactSurfacePoint::in_face(f, third, third, third), mesh) == centroid);

  const ism::Halfedge_index h = mesh.halfedge(f);
  const Exact_point_3 mid = CGAL::midpoint(Exact_point_3(mesh.point(mesh.source(h)).x(), mesh.point(mesh.source(h)).y(), mesh.point(mesh.source(h)).z()),
                                           Exact_point_3(mesh.point(mesh.target(h)).x(), mesh.point(mesh.target(h)).y(), mesh.point(mesh.target(h)).z()));
  CHECK(ism::exact_position_3(SurfacePoint::on_edge(h, 0.5), mesh) == mid);
  CHECK(ism::exact_position_3(SurfacePoint::on_vertex(corners[1]), mesh) == p1);
  CHECK(ism::position_3(SurfacePoint::on_edge(h, 0.5), mesh) == ism::round_to_double(mid));
}

TEST_CASE("surface points outside their element are invalid", "[kernel][surface_point]") {
  const Mesh mesh = ism::read_mesh(ism::test::fixture("topology/cube_relative_quads.obj"));
  const ism::Halfedge_index h(0);
  CHECK(ism::is_valid(SurfacePoint::on_edge(h, 0.0), mesh));
  CHECK(ism::is_valid(SurfacePoint::on_edge(h, 1.0), mesh));
  CHECK_FALSE(ism::is_valid(SurfacePoint::on_edge(h, 1.5), mesh));
  CHECK_FALSE(ism::is_valid(SurfacePoint::on_edge(h, -1e-300), mesh));
  CHECK_FALSE(ism::is_valid(SurfacePoint::on_edge(h, std::nan("")), mesh));
  CHECK_FALSE(ism::is_valid(SurfacePoint::in_face(ism::Face_index(0), 0, 0, 0), mesh));
  CHECK_FALSE(ism::is_valid(SurfacePoint::in_face(ism::Face_index(0), 1, -0.5, 1), mesh));
  CHECK_FALSE(ism::is_valid(SurfacePoint::in_face(ism::Face_index(12), 1, 1, 1), mesh));
  CHECK_FALSE(ism::is_valid(SurfacePoint::on_vertex(ism::Vertex_index(8)), mesh));
  CHECK(ism::is_valid(ism::ExactSurfacePoint::on_edge(h, ism::Exact_rational(1) / 3), mesh));
}
