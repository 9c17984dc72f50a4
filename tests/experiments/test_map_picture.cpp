// Pictures (experiments/picture, kernel/io/write_png): the PNG reads back as the same
// pixels and is the same bytes each time; the rasterizer draws a triangle where it
// projects, keeps the nearer of two, and stays inside its panel; a map's picture has
// the documented size with something drawn in each of its seven panels.
#include <catch2/catch.hpp>

#include <png.h>

#include <filesystem>

#include "experiments/picture/map_picture.h"
#include "experiments/picture/render_mesh.h"
#include "kernel/io/map_file.h"
#include "kernel/io/read_file.h"
#include "tests/test_paths.h"
#include "validation/map_certificate.h"

namespace ism {
namespace {

io::RgbImage read_png(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  REQUIRE(png_image_begin_read_from_file(&png, path.c_str()) != 0);
  png.format = PNG_FORMAT_RGB;
  io::RgbImage image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.rgb.resize(PNG_IMAGE_SIZE(png));
  REQUIRE(png_image_finish_read(&png, nullptr, image.rgb.data(), 0, nullptr) != 0);
  return image;
}

const std::uint8_t* pixel(const io::RgbImage& image, int x, int y) {
  return image.rgb.data() + 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(x));
}

bool background(const io::RgbImage& image, int x, int y) {
  const std::uint8_t* p = pixel(image, x, y);
  return p[0] == 255 && p[1] == 255 && p[2] == 255;
}

// Pixels of the panel that are not background.
std::size_t drawn(const io::RgbImage& image, const Panel& panel) {
  std::size_t n = 0;
  for (int y = panel.y; y < panel.y + panel.height; ++y)
    for (int x = panel.x; x < panel.x + panel.width; ++x) n += !background(image, x, y);
  return n;
}

std::string scratch(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("ism_test_" + name)).string();
}

}  // namespace

TEST_CASE("a PNG reads back as the same pixels, the same bytes every time", "[picture]") {
  io::RgbImage image = blank_image(7, 5, 0);
  for (std::size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = static_cast<std::uint8_t>(i * 37 % 256);
  const std::string first = scratch("first.png"), second = scratch("second.png");
  io::write_png(first, image);
  io::write_png(second, image);
  const io::RgbImage back = read_png(first);
  CHECK(back.width == 7);
  CHECK(back.height == 5);
  CHECK(back.rgb == image.rgb);
  CHECK(io::read_file(first) == io::read_file(second));
  image.rgb.pop_back();
  CHECK_THROWS_WITH(io::write_png(first, image), Catch::Contains("do not match a 7 x 5 image"));
  CHECK_THROWS_WITH(io::write_png("/no/such/folder/x.png", back), Catch::Contains("/no/such/folder/x.png"));
  std::filesystem::remove(first);
  std::filesystem::remove(second);
}

TEST_CASE("the rasterizer draws a triangle where it projects, the nearer of two, inside its panel", "[picture]") {
  // Seen along -z with y up: x to the right, y up, larger z nearer.
  View view;
  view.forward = Vector_3(0, 0, -1);
  const std::vector<Point_3> points{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
  const std::vector<Triangle> far{{0, 1, 2}}, both{{0, 1, 2}, {3, 4, 5}};
  std::vector<double> colors;
  for (int v = 0; v < 6; ++v) {
    const bool near = v >= 3;
    colors.insert(colors.end(), {near ? 0.0 : 1.0, 0.0, near ? 1.0 : 0.0});  // far red, near blue
  }
  io::RgbImage image = blank_image(300, 100);
  const Panel panel{100, 0, 100, 100};
  render_mesh(image, panel, points, far, colors, view);
  // The right angle sits at the lower left of the panel's 90 % square, the hypotenuse
  // runs to the upper right: a point near the corner is drawn, the opposite one is not.
  CHECK(!background(image, 110, 88));
  CHECK(background(image, 188, 10));
  CHECK(pixel(image, 110, 88)[0] > 0);
  CHECK(pixel(image, 110, 88)[2] == 0);
  CHECK(drawn(image, {0, 0, 100, 100}) == 0);
  CHECK(drawn(image, {200, 0, 100, 100}) == 0);
  // The nearer copy hides the farther one.
  image = blank_image(300, 100);
  render_mesh(image, panel, points, both, colors, view);
  CHECK(pixel(image, 110, 88)[0] == 0);
  CHECK(pixel(image, 110, 88)[2] > 0);
}

TEST_CASE("a map's picture: 5 x 2 panels, each with the mesh or a morph frame drawn", "[picture]") {
  const InterSurfaceMap map = read_map(test::fixture("fuzz/octahedra.ismap"));
  REQUIRE(certify_map(map).valid);
  const int size = 40;
  const io::RgbImage image = map_picture(map, size, VertexPathKind::arap);
  CHECK(image.width == 5 * size);
  CHECK(image.height == 2 * size);
  CHECK(drawn(image, {0, 0, 100, 40}) > 100);
  CHECK(drawn(image, {100, 0, 100, 40}) > 100);
  for (int k = 0; k < 5; ++k) CHECK(drawn(image, {k * size, size, size, size}) > 100);
  // Deterministic: drawn again, the same pixels.
  CHECK(map_picture(map, size, VertexPathKind::arap).rgb == image.rgb);
}

}  // namespace ism
