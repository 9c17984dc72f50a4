// Texture transfer honours seams: with every source face its own chart (a seam along
// every edge), each transferred corner's coordinates are its point's barycentric
// coordinates in its cell's source face, so they give back the point on the source
// exactly (to rounding). Reading a textured OBJ refuses corners without coordinates.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "algorithms/morph/morph.h"
#include "algorithms/transfer/texture_transfer.h"
#include "kernel/error.h"
#include "kernel/io/map_file.h"
#include "kernel/io/read_mesh.h"
#include "kernel/io/read_obj_texture.h"
#include "tests/test_paths.h"

namespace {

// The map's mesh A as an OBJ where face f's corners have texture coordinates
// (0,0), (1,0), (0,1) of their own: 3 F coordinates, a seam on every edge.
std::string write_face_charts(const ism::InterSurfaceMap& map, const std::string& path) {
  std::ofstream out(path);
  for (const ism::Point_3& p : map.mesh_a.points) out << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
  for (std::size_t f = 0; f < map.mesh_a.triangles.size(); ++f) out << "vt 0 0\nvt 1 0\nvt 0 1\n";
  for (std::size_t f = 0; f < map.mesh_a.triangles.size(); ++f) {
    const ism::Triangle& t = map.mesh_a.triangles[f];
    out << "f " << t[0] + 1 << "/" << 3 * f + 1 << " " << t[1] + 1 << "/" << 3 * f + 2 << " " << t[2] + 1 << "/"
        << 3 * f + 3 << "\n";
  }
  return path;
}

}  // namespace

TEST_CASE("texture coordinates transferred through a map give back the source point", "[transfer][texture]") {
  const ism::InterSurfaceMap map = ism::read_map(ism::test::fixture("fuzz/octahedra.ismap"));
  const std::string path = (std::filesystem::temp_directory_path() / "ism_test_face_charts.obj").string();
  write_face_charts(map, path);
  const ism::TriangleSoup soup = ism::read_triangle_soup(path);
  const ism::ObjTexture texture = ism::read_obj_texture(path, soup);
  REQUIRE(texture.corners.size() == map.mesh_a.triangles.size());
  const ism::TexturedSurface s = ism::transfer_texture(map, true, soup.triangles, texture);
  REQUIRE(s.points.size() == map.nodes.size());
  REQUIRE(s.triangles.size() == s.corners.size());
  std::size_t triangle = 0;
  for (std::size_t cell = 0; cell < map.cell_count(); ++cell) {
    const ism::Triangle& face = map.mesh_a.triangles[map.cell_face_a[cell]];
    const std::size_t fan = map.cell_offsets[cell + 1] - map.cell_offsets[cell] - 2;
    for (std::size_t k = 0; k < fan; ++k, ++triangle) {
      for (int c = 0; c < 3; ++c) {
        const std::array<double, 2> uv = s.coordinates[s.corners[triangle][c]];
        const ism::Point_3 &p0 = map.mesh_a.points[face[0]], &p1 = map.mesh_a.points[face[1]],
                           &p2 = map.mesh_a.points[face[2]];
        const double w0 = 1 - uv[0] - uv[1];
        const ism::Point_3 back(w0 * p0.x() + uv[0] * p1.x() + uv[1] * p2.x(), w0 * p0.y() + uv[0] * p1.y() + uv[1] * p2.y(),
                                w0 * p0.z() + uv[0] * p1.z() + uv[1] * p2.z());
        const ism::Point_3 want = ism::place_position(map.nodes[s.triangles[triangle][c]].on_a, map.mesh_a);
        REQUIRE(CGAL::squared_distance(back, want) < 1e-24);
        REQUIRE(uv[0] >= -1e-15);
        REQUIRE(uv[1] >= -1e-15);
        REQUIRE(uv[0] + uv[1] <= 1 + 1e-15);
      }
    }
  }
  // The target geometry is B's: the same points the morph ends at.
  const ism::MorphMesh morph = ism::morph_mesh(map);
  CHECK(s.points == morph.on_b);
  CHECK(s.triangles == morph.triangles);
  std::filesystem::remove(path);
}

TEST_CASE("a textured OBJ needs a texture coordinate at every corner", "[transfer][texture]") {
  const std::string path = (std::filesystem::temp_directory_path() / "ism_test_untextured.obj").string();
  {
    std::ofstream out(path);
    out << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvt 0 0\n";
    out << "f 1/1 2/1 3/1\nf 1/1 3 4/1\n";
  }
  const ism::TriangleSoup soup = ism::read_triangle_soup(path);
  CHECK_THROWS_WITH(ism::read_obj_texture(path, soup), Catch::Contains("line 7") && Catch::Contains("no texture coordinate"));
  {
    std::ofstream out(path);
    out << "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/4\n";
  }
  CHECK_THROWS_WITH(ism::read_obj_texture(path, ism::read_triangle_soup(path)), Catch::Contains("out of range"));
  {
    // 2^32 + 1 must not wrap onto coordinate 1.
    std::ofstream out(path);
    out << "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/4294967297 2/1 3/1\n";
  }
  CHECK_THROWS_WITH(ism::read_obj_texture(path, ism::read_triangle_soup(path)), Catch::Contains("out of range"));
  std::filesystem::remove(path);
}
