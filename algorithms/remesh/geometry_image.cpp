#include "algorithms/remesh/geometry_image.h"

#include <cmath>
#include <map>

#include "algorithms/remesh/sphere_locator.h"
#include "algorithms/remesh/surface_sample.h"
#include "algorithms/remesh/torus_raster.h"
#include "kernel/error.h"
#include "kernel/predicates.h"

namespace ism {

namespace {

// (2k - (N - 1)) / (N - 1): an exact integer numerator, one rounding, so pixel k and
// pixel N - 1 - k get exactly opposite coordinates.
double square_coordinate(std::size_t k, std::size_t size) {
  const double n = static_cast<double>(size - 1);
  return (2.0 * static_cast<double>(k) - n) / n;
}

double sign_of(double x) { return x < 0 ? -1.0 : 1.0; }

}  // namespace

Point_3 octahedral_point(std::size_t i, std::size_t j, std::size_t size) {
  const double u = square_coordinate(i, size), v = square_coordinate(j, size);
  const double z = 1.0 - std::abs(u) - std::abs(v);
  if (z >= 0) return {u, v, z};
  // Folded corner: reflect across the diamond's edge. Adding 0.0 turns -0 into +0, so
  // glued border pixels compare equal.
  return {sign_of(u) * (1.0 - std::abs(v)) + 0.0, sign_of(v) * (1.0 - std::abs(u)) + 0.0, z};
}

GeometryImage octahedral_geometry_image(const Mesh& mesh, const std::vector<Point_3>& sphere_xyz, std::size_t size) {
  if (size < 3 || size % 2 == 0)
    throw PreconditionError("an octahedral geometry image needs an odd size of at least 3 (got " +
                            std::to_string(size) + ")");
  GeometryImage image{GeometryImageKind::octahedral, size, std::vector<Point_3>(size * size)};
  SphereLocator locator(mesh, sphere_xyz);
  for (std::size_t j = 0; j < size; ++j) {
    for (std::size_t k = 0; k < size; ++k) {
      // Boustrophedon order: consecutive queries are neighbours, so each walk is short.
      const std::size_t i = j % 2 == 0 ? k : size - 1 - k;
      image.pixels[j * size + i] = sample_position(mesh, locator.locate(octahedral_point(i, j, size)));
    }
  }
  return image;
}

GeometryImage toroidal_geometry_image(const Mesh& mesh, const TorusChart& chart, std::size_t size) {
  // Below 4 the periodic grid has fewer than 3 x 3 points and is no surface.
  if (size < 4) throw PreconditionError("a toroidal geometry image needs a size of at least 4 (got " + std::to_string(size) + ")");
  const std::size_t m = size - 1;
  const std::vector<SurfaceSample> samples = sample_flat_torus(mesh, chart, m);
  GeometryImage image{GeometryImageKind::toroidal, size, {}};
  image.pixels.reserve(size * size);
  for (std::size_t j = 0; j < size; ++j)
    for (std::size_t i = 0; i < size; ++i) image.pixels.push_back(sample_position(mesh, samples[(j % m) * m + i % m]));
  return image;
}

ImageSurface image_surface(const GeometryImage& image) {
  const std::size_t n = image.size;
  ImageSurface s;
  if (image.kind == GeometryImageKind::toroidal) {
    const std::size_t m = n - 1;
    for (std::size_t j = 0; j < m; ++j)
      for (std::size_t i = 0; i < m; ++i) s.points.push_back(image.pixels[j * n + i]);
    const auto at = [m](std::size_t i, std::size_t j) { return static_cast<Index>((j % m) * m + (i % m)); };
    for (std::size_t j = 0; j < m; ++j)
      for (std::size_t i = 0; i < m; ++i) s.faces.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
    return s;
  }
  // Weld pixels by their octahedron point, exact in doubles (octahedral_point).
  std::map<std::array<double, 3>, Index> welded;
  std::vector<Index> vertex(n * n);
  std::vector<Point_3> on_octahedron;
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < n; ++i) {
      const Point_3 o = octahedral_point(i, j, n);
      const auto [it, inserted] = welded.emplace(std::array<double, 3>{o.x(), o.y(), o.z()},
                                                 static_cast<Index>(s.points.size()));
      if (inserted) {
        s.points.push_back(image.pixels[j * n + i]);
        on_octahedron.push_back(o);
      }
      vertex[j * n + i] = it->second;
    }
  }
  const std::size_t half = (n - 1) / 2;
  const auto add = [&](Index a, Index b, Index c) {
    // Counterclockwise seen from outside the octahedron, which the sphere embedding
    // turns into the input's orientation.
    if (orientation_3_origin(on_octahedron[a], on_octahedron[b], on_octahedron[c]) == Orientation::negative)
      std::swap(b, c);
    s.faces.push_back({a, b, c});
  };
  for (std::size_t j = 0; j + 1 < n; ++j) {
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const Index p00 = vertex[j * n + i], p10 = vertex[j * n + i + 1], p01 = vertex[(j + 1) * n + i],
                  p11 = vertex[(j + 1) * n + i + 1];
      // Inside a quadrant of the square the octahedron's slanted edges (|u| + |v| = 1)
      // have slope -sign(u v); every pixel square is cut along that diagonal.
      const bool same_sign = (i < half) == (j < half);
      if (same_sign) {
        add(p00, p10, p01);
        add(p10, p11, p01);
      } else {
        add(p00, p10, p11);
        add(p00, p11, p01);
      }
    }
  }
  return s;
}

}  // namespace ism
