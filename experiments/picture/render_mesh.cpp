#include "experiments/picture/render_mesh.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ism {
namespace {

Vector_3 unit(const Vector_3& v) {
  const double length = std::sqrt(v.squared_length());
  return length > 0 ? v / length : v;
}

// 2D edge function: twice the signed area of (a, b, p).
double edge(double ax, double ay, double bx, double by, double px, double py) {
  return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

std::uint8_t channel(double value) {
  return static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(value, 0.0, 1.0)));
}

}  // namespace

io::RgbImage blank_image(int width, int height, std::uint8_t grey) {
  io::RgbImage image;
  image.width = width;
  image.height = height;
  image.rgb.assign(3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height), grey);
  return image;
}

void render_mesh(io::RgbImage& image, const Panel& panel, const std::vector<Point_3>& points,
                 const std::vector<Triangle>& triangles, const std::vector<double>& colors, const View& view) {
  if (points.empty() || panel.width <= 0 || panel.height <= 0) return;
  // Camera frame: right, up and towards the viewer.
  const Vector_3 back = unit(-view.forward);
  const Vector_3 right = unit(CGAL::cross_product(view.up, back));
  const Vector_3 up = CGAL::cross_product(back, right);
  const Vector_3 light = unit(back + 0.5 * up + 0.3 * right);
  std::vector<std::array<double, 3>> screen(points.size());
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vector_3 p = points[i] - CGAL::ORIGIN;
    screen[i] = {p * right, p * up, p * back};
    x0 = std::min(x0, screen[i][0]), x1 = std::max(x1, screen[i][0]);
    y0 = std::min(y0, screen[i][1]), y1 = std::max(y1, screen[i][1]);
  }
  // Fit the projected bounding box into the panel with a 5 % margin, centred.
  const double extent = std::max(x1 - x0, y1 - y0);
  const double size = 0.9 * std::min(panel.width, panel.height);
  const double scale = extent > 0 ? size / extent : 1.0;
  const double cx = panel.x + 0.5 * panel.width, cy = panel.y + 0.5 * panel.height;
  for (auto& s : screen) {
    s[0] = cx + (s[0] - 0.5 * (x0 + x1)) * scale;
    s[1] = cy - (s[1] - 0.5 * (y0 + y1)) * scale;  // image rows grow downwards
  }
  std::vector<double> depth(static_cast<std::size_t>(panel.width) * static_cast<std::size_t>(panel.height),
                            -std::numeric_limits<double>::infinity());
  for (const Triangle& t : triangles) {
    const auto &a = screen[t[0]], &b = screen[t[1]], &c = screen[t[2]];
    const double area = edge(a[0], a[1], b[0], b[1], c[0], c[1]);
    if (!(std::abs(area) > 0)) continue;
    const Vector_3 normal =
        unit(CGAL::cross_product(points[t[1]] - points[t[0]], points[t[2]] - points[t[0]]));
    const double shade = 0.3 + 0.7 * std::abs(normal * light);  // two-sided
    const int px0 = std::max(panel.x, static_cast<int>(std::floor(std::min({a[0], b[0], c[0]}))));
    const int px1 = std::min(panel.x + panel.width - 1, static_cast<int>(std::ceil(std::max({a[0], b[0], c[0]}))));
    const int py0 = std::max(panel.y, static_cast<int>(std::floor(std::min({a[1], b[1], c[1]}))));
    const int py1 = std::min(panel.y + panel.height - 1, static_cast<int>(std::ceil(std::max({a[1], b[1], c[1]}))));
    for (int y = py0; y <= py1; ++y)
      for (int x = px0; x <= px1; ++x) {
        const double sx = x + 0.5, sy = y + 0.5;
        const double w0 = edge(b[0], b[1], c[0], c[1], sx, sy) / area;
        const double w1 = edge(c[0], c[1], a[0], a[1], sx, sy) / area;
        const double w2 = 1.0 - w0 - w1;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        const double z = w0 * a[2] + w1 * b[2] + w2 * c[2];
        double& stored = depth[static_cast<std::size_t>(y - panel.y) * static_cast<std::size_t>(panel.width) +
                               static_cast<std::size_t>(x - panel.x)];
        if (z <= stored) continue;
        stored = z;
        std::uint8_t* pixel = image.rgb.data() + 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
                                                      static_cast<std::size_t>(x));
        for (int k = 0; k < 3; ++k)
          pixel[k] = channel(shade * (w0 * colors[3 * t[0] + k] + w1 * colors[3 * t[1] + k] + w2 * colors[3 * t[2] + k]));
      }
  }
}

}  // namespace ism
