// Geometry images (Gu, Gortler and Hoppe 2002; Schreiner et al. 2004, slide 28): a
// surface resampled on an N x N grid of pixels, each holding a position.
//  - octahedral (genus 0; Praun and Hoppe 2003): the square [-1, 1]^2 unfolds the
//    octahedron |x| + |y| + |z| = 1, its upper half the inner diamond |u| + |v| <= 1 and
//    its lower half the four corners folded out; pixel (i, j) is at
//    u = (2i - (N - 1)) / (N - 1), v likewise, and the sphere embedding maps the
//    octahedron point there (centrally projected) to the surface. The square's border
//    is glued to itself: (u, +-1) is the same point as (-u, +-1), and likewise on the
//    left and right sides; the four corners are one point, the south pole.
//  - toroidal (genus 1): pixel (i, j) is the flat torus point (i / (N - 1), j / (N - 1)),
//    so the last row and column repeat the first (the torus is periodic).
// Pixels are stored row by row, pixel (i, j) at j * N + i, row 0 at the bottom (v = -1
// or 0), as a floating-point image has it (kernel/io/write_pfm.h).
#pragma once

#include <cstddef>
#include <vector>

#include "kernel/mesh.h"
#include "kernel/torus_chart.h"
#include "kernel/triangle_soup.h"

namespace ism {

enum class GeometryImageKind { octahedral, toroidal };

struct GeometryImage {
  GeometryImageKind kind = GeometryImageKind::octahedral;
  std::size_t size = 0;
  std::vector<Point_3> pixels;  // size * size positions, row by row from the bottom
};

// The octahedron point of pixel (i, j), exactly symmetric in the image's mirror folds.
// \pre size is odd and at least 3 (so the octahedron's edges run along pixel rows,
//      columns and diagonals).
Point_3 octahedral_point(std::size_t i, std::size_t j, std::size_t size);

// \pre sphere_xyz certifies; size odd, >= 3.
GeometryImage octahedral_geometry_image(const Mesh& mesh, const std::vector<Point_3>& sphere_xyz, std::size_t size);

// \pre the chart certifies; size >= 4.
GeometryImage toroidal_geometry_image(const Mesh& mesh, const TorusChart& chart, std::size_t size);

// The image read as a surface. Octahedral: each pixel square cut into two triangles
// along the diagonal that follows the octahedron's edges, the border pixels welded
// where the unfolding glues them: a closed genus-0 triangle mesh whose faces keep the
// input's orientation. Toroidal: one quad per pixel square, the last row and column
// welded onto the first: a closed genus-1 quad mesh, every vertex of valence 4.
struct ImageSurface {
  std::vector<Point_3> points;
  std::vector<std::vector<Index>> faces;
};
ImageSurface image_surface(const GeometryImage& image);

}  // namespace ism
