// The map file reader on what the writer produces and on hand-edited variants: cells of
// any size anywhere (the last line included), trailing blanks, round trips, and the
// certificate naming the mesh whose face a misplaced node is not on.
#include <catch2/catch.hpp>

#include <algorithm>

#include "kernel/io/map_file.h"
#include "tests/brute_force_overlay.h"
#include "validation/map_certificate.h"

namespace ism {
namespace {

std::size_t cell_size(const InterSurfaceMap& map, std::size_t c) { return map.cell_offsets[c + 1] - map.cell_offsets[c]; }

// The same map with cell `last` moved to the end.
InterSurfaceMap with_cell_last(const InterSurfaceMap& map, std::size_t last) {
  InterSurfaceMap out = map;
  out.cell_offsets = {0};
  out.cell_nodes.clear();
  out.cell_face_a.clear();
  out.cell_face_b.clear();
  auto add = [&](std::size_t c) {
    out.add_cell(map.cell_face_a[c], map.cell_face_b[c],
                 std::vector<std::uint32_t>(map.cell_nodes.begin() + map.cell_offsets[c],
                                            map.cell_nodes.begin() + map.cell_offsets[c + 1]));
  };
  for (std::size_t c = 0; c < map.cell_count(); ++c)
    if (c != last) add(c);
  add(last);
  return out;
}

TEST_CASE("a map without a partition whose last cell is large reads back", "[map_file]") {
  const InterSurfaceMap base = test::overlay_map(5, 7);
  REQUIRE_FALSE(base.has_partition);
  std::size_t largest = 0;
  for (std::size_t c = 0; c < base.cell_count(); ++c)
    if (cell_size(base, c) > cell_size(base, largest)) largest = c;
  REQUIRE(cell_size(base, largest) >= 4);
  const InterSurfaceMap map = with_cell_last(base, largest);
  const std::string text = format_map(map);
  const InterSurfaceMap back = parse_map(text, "last_cell.ismap");
  CHECK(format_map(back) == text);
  CHECK(certify_map(back).valid);

  // Trailing blanks on the last cell's line (hand-edited files) change nothing.
  std::string padded = text;
  const std::size_t end_line = padded.rfind("end\n");
  REQUIRE(end_line != std::string::npos);
  padded.insert(end_line - 1, "   \t ");
  CHECK(format_map(parse_map(padded, "padded.ismap")) == text);

  // A cell that claims more nodes than its line holds is still refused, by name.
  std::string short_line = text;
  const std::size_t last_line = short_line.rfind('\n', end_line - 2) + 1;
  const std::size_t size_at = short_line.find(' ', short_line.find(' ', last_line) + 1) + 1;
  short_line.replace(size_at, short_line.find(' ', size_at) - size_at, "99");
  CHECK_THROWS_WITH(parse_map(short_line, "short.ismap"), Catch::Contains("short.ismap") && Catch::Contains("cell size 99"));
}

TEST_CASE("a node off its cell's face of B is reported on B's face", "[map_file][map_certificate]") {
  InterSurfaceMap map = test::overlay_map(5, 7);
  // A node that is a vertex of A and inside a face of B, moved into another face of B.
  std::uint32_t n = 0;
  while (!(map.nodes[n].on_a.kind == MapPlace::Kind::vertex && map.nodes[n].on_b.kind == MapPlace::Kind::face)) ++n;
  const std::uint32_t face = map.nodes[n].on_b.ids[0];
  map.nodes[n].on_b = MapPlace::face(face == 0 ? 1 : 0, 1, 2, 3);
  const MapCertificate c = certify_map(map);
  REQUIRE_FALSE(c.valid);
  CHECK(c.check == MapCheck::vertex_location);
  INFO(c.message);
  CHECK_THAT(c.message, Catch::Contains("is not placed on the cell's face") && Catch::Contains("of B"));
}

}  // namespace
}  // namespace ism
