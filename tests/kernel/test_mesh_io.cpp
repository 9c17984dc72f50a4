// Readers: every format, the file's vertex order, polygons, and one located error for
// each kind of malformed file in tests/data/malformed.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "kernel/error.h"
#include "kernel/io/read_mesh.h"
#include "tests/test_paths.h"

namespace {

using ism::MeshFormat;
using ism::TriangleSoup;

TriangleSoup parse(const std::string& text, MeshFormat format) {
  return ism::parse_triangle_soup(text, format, "inline");
}

// The same tetrahedron in every text format.
const char* tetra_obj =
    "# tetrahedron\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 1\nvt 0 0\n"
    "f 1/1/1 3/1/1 2/1/1\nf 1//1 2//1 4//1\nf -4 -1 -2\nf 2 3 4\n";
const char* tetra_off = "COFF 4 4 0\n0 0 0 255 0 0 255\n1 0 0 1 1 1 1\n0 1 0 1 1 1 1\n0 0 1 1 1 1 1\n"
                        "3 0 2 1\n3 0 1 3 0.5 0.5 0.5\n3 0 3 2\n3 1 2 3\n";
const char* tetra_ply =
    "ply\nformat ascii 1.0\ncomment tetra\nelement vertex 4\nproperty double x\nproperty double y\n"
    "property double z\nproperty uchar red\nelement face 4\nproperty list uchar int vertex_indices\n"
    "end_header\n0 0 0 1\n1 0 0 1\n0 1 0 1\n0 0 1 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
const char* tetra_stl =
    "solid tetra\n"
    "facet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nendloop\nendfacet\n"
    "facet normal 0 -1 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 1\nendloop\nendfacet\n"
    "facet normal -1 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 1\nvertex 0 1 0\nendloop\nendfacet\n"
    "facet normal 1 1 1\nouter loop\nvertex 1 0 0\nvertex 0 1 0\nvertex 0 0 1\nendloop\nendfacet\n"
    "endsolid tetra\n";

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("every format reads the same tetrahedron", "[kernel][io]") {
  const TriangleSoup obj = parse(tetra_obj, MeshFormat::obj);
  const TriangleSoup off = parse(tetra_off, MeshFormat::off);
  const TriangleSoup ply = parse(tetra_ply, MeshFormat::ply);
  REQUIRE(obj.points.size() == 4);
  REQUIRE(obj.triangles.size() == 4);
  CHECK(obj.triangles[2] == ism::Triangle{0, 3, 2});  // relative indices -4 -1 -2
  for (const TriangleSoup* other : {&off, &ply}) {
    CHECK(other->points == obj.points);
    CHECK(other->triangles == obj.triangles);
  }
  // STL numbers merged corners by first appearance: 0 (0,0,0), 1 (0,1,0), 2 (1,0,0), 3 (0,0,1).
  const TriangleSoup stl = parse(tetra_stl, MeshFormat::stl);
  REQUIRE(stl.points.size() == 4);
  CHECK(stl.points[1] == ism::Point_3(0, 1, 0));
  CHECK(stl.triangles[0] == ism::Triangle{0, 1, 2});
  CHECK(stl.triangles[3] == ism::Triangle{2, 1, 3});
}

TEST_CASE("a UTF-8 byte order mark does not hide the first vertex", "[kernel][io]") {
  const TriangleSoup soup = parse("\xEF\xBB\xBFv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", MeshFormat::obj);
  CHECK(soup.points.size() == 3);
  CHECK(soup.points[0] == ism::Point_3(0, 0, 0));
}

TEST_CASE("binary PLY and STL read like their text forms", "[kernel][io]") {
  const TriangleSoup ply = ism::read_triangle_soup(ism::test::fixture("malformed/valid_binary_be.ply"));
  CHECK(ply.points.size() == 4);
  CHECK(ply.points[2] == ism::Point_3(1, 1, 0));
  CHECK(ply.triangles == std::vector<ism::Triangle>{{0, 1, 2}, {0, 2, 3}});
  // Little endian, float coordinates, a property after the corner list.
  const TriangleSoup le = ism::read_triangle_soup(ism::test::fixture("malformed/valid_binary_le.ply"));
  CHECK(le.points == ply.points);
  CHECK(le.triangles == ply.triangles);
  const TriangleSoup stl = ism::read_triangle_soup(ism::test::fixture("malformed/valid_binary.stl"));
  const TriangleSoup text = parse(tetra_stl, MeshFormat::stl);
  CHECK(stl.points == text.points);
  CHECK(stl.triangles == text.triangles);
}

TEST_CASE("polygons are fan-triangulated with a warning", "[kernel][io]") {
  const TriangleSoup cube = ism::read_triangle_soup(ism::test::fixture("topology/cube_relative_quads.obj"));
  CHECK(cube.file_faces == 6);
  CHECK(cube.polygons_triangulated == 6);
  CHECK(cube.triangles.size() == 12);
  // First quad `f -8 -5 -6 -7` is (0 3 2 1): a fan from corner 0.
  CHECK(cube.triangles[0] == ism::Triangle{0, 3, 2});
  CHECK(cube.triangles[1] == ism::Triangle{0, 2, 1});
  CHECK(cube.source_face[1] == 0);
  REQUIRE(cube.warnings.size() == 1);
  CHECK_THAT(cube.warnings[0], Catch::Contains("triangulated 6 polygon faces"));
}

TEST_CASE("quad pyramid_frame.obj triangulates to the shared pyramid_frame_tri.obj", "[kernel][io][shared]") {
  const TriangleSoup quads = ism::read_triangle_soup(ism::test::shared_mesh("HomologyInference/pyramid_frame.obj"));
  const TriangleSoup tris = ism::read_triangle_soup(ism::test::shared_mesh("HomologyInference/pyramid_frame_tri.obj"));
  CHECK(quads.file_faces == 5632);
  CHECK(quads.points == tris.points);
  CHECK(quads.triangles == tris.triangles);
}

TEST_CASE("vertices keep the file order that landmark files index", "[kernel][io][shared]") {
  // .vts rows are `id x y z` with the vertex's exact coordinates (MANIFEST.md).
  for (const std::string name : {"381", "391", "398"}) {
    const std::string base = ism::test::shared_mesh("surface-maps-via-adaptive-triangulations/shrec/" + name);
    const TriangleSoup soup = ism::read_triangle_soup(base + ".off");
    std::ifstream vts(base + ".vts");
    REQUIRE(vts);
    std::size_t id = 0, rows = 0;
    double x = 0, y = 0, z = 0;
    while (vts >> id >> x >> y >> z) {
      REQUIRE(id < soup.points.size());
      CHECK(soup.points[id] == ism::Point_3(x, y, z));
      ++rows;
    }
    CHECK(rows == 21);
  }
}

TEST_CASE("unknown extensions and missing files are input errors", "[kernel][io]") {
  CHECK_THROWS_AS(ism::read_triangle_soup(ism::test::fixture("malformed/unknown_extension.xyz")), ism::InputError);
  CHECK_THROWS_AS(ism::read_triangle_soup(ism::test::fixture("malformed/does_not_exist.obj")), ism::InputError);
  const auto directory = std::filesystem::temp_directory_path() / "ism_test_a_directory.obj";
  std::filesystem::create_directories(directory);
  CHECK_THROWS_AS(ism::read_triangle_soup(directory.string()), ism::InputError);
}

TEST_CASE("every malformed file is rejected with its reason", "[kernel][io]") {
  struct Case {
    const char* file;
    const char* reason;
  };
  const Case cases[] = {
      {"empty.obj", "empty file"},
      {"truncated_vertices.off", "truncated: 4 vertices declared, 2 present"},
      {"truncated_faces.off", "truncated: 2 faces declared, 1 present"},
      {"garbage.obj", "binary data in a text file"},
      {"garbage.off", "binary data in a text file"},
      {"garbage.ply", "not a PLY file"},
      {"garbage.stl", "binary data in a text file"},
      {"absurd_count.ply", "header declares 4000000000 vertex elements"},
      {"absurd_count.off", "header declares 99999999999 vertices"},
      {"truncated_binary.ply", "truncated"},
      {"size_mismatch.stl", "binary STL size mismatch"},
      {"nan_coordinate.obj", "is not finite"},
      {"inf_coordinate.off", "is not finite"},
      {"index_out_of_range.obj", "names vertex 8, but there are 3 vertices"},
      {"index_out_of_range.off", "names vertex 7, but there are 3 vertices"},
      {"index_zero.obj", "vertex index 0 (OBJ indices start at 1)"},
      {"relative_index_too_far.obj", "reaches before the first vertex"},
      {"repeated_corner.obj", "repeats a vertex"},
      {"two_corners.off", "a face needs at least 3"},
      {"no_z.ply", "no scalar property 'z'"},
      {"point_cloud.ply", "no face element"},
      {"not_a_ply.ply", "not a PLY file"},
      {"no_faces.obj", "no faces"},
      {"not_a_number.off", "expected a number, found 'zero'"},
      {"two_vertex_facet.stl", "facet has 2 vertices"},
      {"truncated_ascii.stl", "facet without endfacet"},
  };
  for (const Case& c : cases) {
    const std::string path = ism::test::fixture(std::string("malformed/") + c.file);
    INFO(c.file);
    try {
      ism::read_triangle_soup(path);
      FAIL("no error for " << c.file);
    } catch (const ism::InputError& e) {
      CHECK(e.file() == path);
      CHECK_THAT(e.problem(), Catch::Contains(c.reason));
      CHECK(std::string(e.what()).find('\n') == std::string::npos);
    }
  }
}

TEST_CASE("errors name the line where the problem is", "[kernel][io]") {
  try {
    parse("v 0 0 0\nv 1 0 0\n\nv 0 1 0\nf 1 2 3\nf 1 2 x\n", MeshFormat::obj);
    FAIL("accepted a bad index");
  } catch (const ism::InputError& e) {
    CHECK(e.where() == "line 6");
  }
}

TEST_CASE("reading does not change the file", "[kernel][io]") {
  const std::string path = ism::test::fixture("topology/cube_relative_quads.obj");
  const std::string before = read_bytes(path);
  ism::read_triangle_soup(path);
  CHECK(read_bytes(path) == before);
}
