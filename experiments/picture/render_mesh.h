// A small software rasterizer for pictures of maps and morphs (ism picture): one
// triangle mesh drawn into a rectangle of an image by orthographic projection along a
// fixed view direction, a depth buffer, per-vertex colours interpolated across each
// triangle and flat two-sided Lambert shading. Drawing only: nothing here decides
// anything about a map.
#pragma once

#include <array>
#include <vector>

#include "kernel/inter_surface_map.h"
#include "kernel/io/write_png.h"

namespace ism {

struct Panel {
  int x = 0, y = 0, width = 0, height = 0;  // in pixels, y from the top
};

// The view every panel shares: looking down `forward` with `up` towards the image's top.
struct View {
  Vector_3 forward{-0.35, -0.45, -1.0}, up{0, 1, 0};
};

// Draws the mesh (points, triangles, 3 colour numbers in [0, 1] per point) scaled to
// fill `panel` with a margin, its bounding box centred. Pixels outside the mesh are
// left as they are. \pre colors.size() == 3 * points.size().
void render_mesh(io::RgbImage& image, const Panel& panel, const std::vector<Point_3>& points,
                 const std::vector<Triangle>& triangles, const std::vector<double>& colors, const View& view = {});

// An image of the size filled with one grey level.
io::RgbImage blank_image(int width, int height, std::uint8_t grey = 255);

}  // namespace ism
