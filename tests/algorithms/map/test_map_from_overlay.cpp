// Maps built from exact sphere overlays: canonical places, shared nodes, a file that
// reads back to the same bytes, determinism, and morph end frames that reproduce the
// inputs (every vertex of A and of B present with its own coordinates, every other
// vertex the exact surface point rounded once).
#include <catch2/catch.hpp>

#include "algorithms/map/map_from_overlay.h"
#include "algorithms/morph/morph.h"
#include "algorithms/overlay/overlay.h"
#include "algorithms/parameterization/sphere_map.h"
#include "kernel/error.h"
#include "kernel/io/map_file.h"
#include "kernel/io/read_mesh.h"
#include "kernel/mesh_hash.h"
#include "tests/test_paths.h"

namespace {

ism::InterSurfaceMap sphere_overlay_map(const std::string& file_a, const std::string& file_b) {
  const ism::Mesh a = ism::read_mesh(file_a), b = ism::read_mesh(file_b);
  const std::vector<ism::Point_3> xyz_a = ism::map_to_sphere(a).xyz, xyz_b = ism::map_to_sphere(b).xyz;
  const ism::MutualTessellation m = ism::overlay_sphere({a, xyz_a}, {b, xyz_b});
  return ism::map_from_overlay(m, ism::OverlayDomain::sphere, a, b, "{\"method\":\"sphere\"}");
}

// The exact point of a place, for exact comparisons.
std::array<ism::Exact_rational, 3> exact_point(const ism::MapPlace& place, const ism::MapMesh& mesh) {
  using Q = ism::Exact_rational;
  std::array<std::uint32_t, 3> corners{place.ids[0], place.ids[1], 0};
  int count = place.kind == ism::MapPlace::Kind::vertex ? 1 : place.kind == ism::MapPlace::Kind::edge ? 2 : 3;
  if (place.kind == ism::MapPlace::Kind::face) {
    const ism::Triangle& t = mesh.triangles[place.ids[0]];
    corners = {t[0], t[1], t[2]};
  }
  Q sum = 0, x = 0, y = 0, z = 0;
  for (int k = 0; k < count; ++k) {
    const Q w(place.weights[k]);
    const ism::Point_3& p = mesh.points[corners[k]];
    sum += w;
    x += w * Q(p.x());
    y += w * Q(p.y());
    z += w * Q(p.z());
  }
  return {Q(x / sum), Q(y / sum), Q(z / sum)};
}

// Every vertex is the place of exactly one node.
void require_every_vertex_once(const ism::InterSurfaceMap& map, int side) {
  const ism::MapMesh& mesh = side == 0 ? map.mesh_a : map.mesh_b;
  std::vector<int> seen(mesh.points.size(), 0);
  for (const ism::MapNode& node : map.nodes) {
    const ism::MapPlace& place = side == 0 ? node.on_a : node.on_b;
    if (place.kind == ism::MapPlace::Kind::vertex) ++seen[place.ids[0]];
  }
  for (int count : seen) REQUIRE(count == 1);
}

}  // namespace

TEST_CASE("a sphere-overlay map names every vertex once, and its file reads back to the same bytes", "[map]") {
  const ism::InterSurfaceMap map = sphere_overlay_map(ism::test::shared_mesh("libigl-tutorial-data/decimated-knight.off"),
                                                      ism::test::shared_mesh("cgal/cactus.off"));
  REQUIRE(map.cell_count() > map.mesh_a.triangles.size());
  require_every_vertex_once(map, 0);
  require_every_vertex_once(map, 1);
  const std::string text = ism::format_map(map);
  const ism::InterSurfaceMap again = ism::parse_map(text, "memory");
  CHECK(ism::format_map(again) == text);
  CHECK(again.mesh_a.hash == ism::mesh_hash(again.mesh_a.points, again.mesh_a.triangles));
  // Determinism: the whole construction again gives the same bytes.
  CHECK(ism::format_map(sphere_overlay_map(ism::test::shared_mesh("libigl-tutorial-data/decimated-knight.off"),
                                           ism::test::shared_mesh("cgal/cactus.off"))) == text);
}

TEST_CASE("morph end frames reproduce both inputs", "[map][morph]") {
  const ism::InterSurfaceMap map = sphere_overlay_map(ism::test::shared_mesh("libigl-tutorial-data/decimated-knight.off"),
                                                      ism::test::shared_mesh("cgal/cactus.off"));
  const ism::MorphMesh morph = ism::morph_mesh(map);
  const std::vector<ism::Point_3> start = ism::morph_frame(morph, 0.0), end = ism::morph_frame(morph, 1.0);
  for (std::size_t i = 0; i < map.nodes.size(); ++i) {
    for (int side = 0; side < 2; ++side) {
      const ism::MapPlace& place = side == 0 ? map.nodes[i].on_a : map.nodes[i].on_b;
      const ism::MapMesh& mesh = side == 0 ? map.mesh_a : map.mesh_b;
      const ism::Point_3& p = side == 0 ? start[i] : end[i];
      if (place.kind == ism::MapPlace::Kind::vertex) {
        REQUIRE(p == mesh.points[place.ids[0]]);
      } else {
        // The exact point lies on the surface; the written one is it, rounded to nearest.
        const std::array<ism::Exact_rational, 3> exact = exact_point(place, mesh);
        REQUIRE(p.x() == ism::round_to_double(exact[0]));
        REQUIRE(p.y() == ism::round_to_double(exact[1]));
        REQUIRE(p.z() == ism::round_to_double(exact[2]));
      }
    }
  }
  // Every triangle is a fan triangle of one cell.
  std::size_t fans = 0;
  for (std::size_t c = 0; c < map.cell_count(); ++c) fans += map.cell_offsets[c + 1] - map.cell_offsets[c] - 2;
  CHECK(morph.triangles.size() == fans);
}

TEST_CASE("map files: malformed content is refused with a located error", "[map][io]") {
  const ism::InterSurfaceMap map = sphere_overlay_map(ism::test::shared_mesh("cgal/sphere.off"),
                                                      ism::test::shared_mesh("cgal/ellipsoid.off"));
  const std::string text = ism::format_map(map);
  const auto refused = [](const std::string& bad) {
    try {
      ism::parse_map(bad, "bad.ismap");
    } catch (const ism::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(refused("") .find("empty") != std::string::npos);
  CHECK(refused("ismap 2\n").find("version 2") != std::string::npos);
  std::string edited = text;
  edited.replace(edited.find("\n0 ") + 1, 1, "1");  // a mesh line edited: hash mismatch
  CHECK(refused(edited).find("hash") != std::string::npos);
  std::string truncated = text.substr(0, text.size() / 2);
  CHECK(refused(truncated).find("line") != std::string::npos);
  std::string zero_weight = text;
  const std::size_t e = zero_weight.find("\ne ");
  REQUIRE(e != std::string::npos);
  // The first edge place's first weight becomes zero: not canonical.
  std::size_t w = e + 3;
  for (int token = 0; token < 2; ++token) w = zero_weight.find(' ', w) + 1;
  zero_weight.replace(w, zero_weight.find(' ', w) - w, "0");
  CHECK(refused(zero_weight).find("strictly positive") != std::string::npos);
}

TEST_CASE("a built mesh keeps the file's corner order, which map files and their hashes rely on", "[map][io]") {
  for (const char* file : {"cgal/sphere.off", "libigl-tutorial-data/camelhead.off", "cgal/elephant.off"}) {
    const ism::TriangleSoup soup = ism::read_triangle_soup(ism::test::shared_mesh(file));
    CHECK(ism::mesh_triangles(ism::build_mesh(soup)) == soup.triangles);
  }
}
