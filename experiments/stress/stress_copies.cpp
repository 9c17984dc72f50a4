#include "experiments/stress/stress_copies.h"

#include <CGAL/Polygon_mesh_processing/measure.h>

#include <cmath>

#include "kernel/error.h"

namespace ism::experiments {
namespace {

// splitmix64 (Steele, Lea and Flood 2014): a counter-based generator, the same bits on
// every platform, unlike std::uniform_real_distribution.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// Uniform in [-1, 1] from the top 53 bits.
double symmetric_unit(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-52 - 1.0; }

struct Box {
  Point_3 centre;
  double diagonal = 0;
};

Box bounding_box(const Mesh& mesh) {
  const CGAL::Bbox_3 b = CGAL::bbox_3(mesh.points().begin(), mesh.points().end());
  const double dx = b.xmax() - b.xmin(), dy = b.ymax() - b.ymin(), dz = b.zmax() - b.zmin();
  return {Point_3((b.xmin() + b.xmax()) / 2, (b.ymin() + b.ymax()) / 2, (b.zmin() + b.zmax()) / 2),
          std::sqrt(dx * dx + dy * dy + dz * dz)};
}

}  // namespace

double remeshing_edge_length(const Mesh& mesh) {
  const double area = CGAL::to_double(CGAL::Polygon_mesh_processing::area(mesh));
  return std::sqrt(4 * area / (std::sqrt(3.0) * 0.6 * static_cast<double>(mesh.number_of_faces())));
}

Mesh noised(const Mesh& mesh, double amplitude, std::uint64_t seed) {
  std::vector<Vector_3> normal(mesh.number_of_vertices(), Vector_3(0, 0, 0));
  for (Face_index f : mesh.faces()) {
    const auto c = face_corners(f, mesh);
    const Vector_3 n = CGAL::cross_product(mesh.point(c[1]) - mesh.point(c[0]), mesh.point(c[2]) - mesh.point(c[0]));
    for (Vertex_index v : c) normal[v.idx()] = normal[v.idx()] + n;  // |n| = twice the area: area weighting
  }
  Mesh out = mesh;
  for (Vertex_index v : out.vertices()) {
    const double length = std::sqrt(normal[v.idx()].squared_length());
    if (!(length > 0)) continue;  // an isolated or flat-fan vertex stays
    const double u = symmetric_unit(mix(seed ^ mix(v.idx())));
    out.point(v) = out.point(v) + (amplitude * u / length) * normal[v.idx()];
  }
  return out;
}

Mesh rigidly_moved(const Mesh& mesh) {
  const Box box = bounding_box(mesh);
  const double norm = std::sqrt(14.0), angle = 40.0 * M_PI / 180.0;
  const double k[3] = {1 / norm, 2 / norm, 3 / norm}, c = std::cos(angle), s = std::sin(angle);
  // Rodrigues: R = c I + s [k]x + (1 - c) k k^T.
  double r[3][3];
  const double cross[3][3] = {{0, -k[2], k[1]}, {k[2], 0, -k[0]}, {-k[1], k[0], 0}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = (i == j ? c : 0) + s * cross[i][j] + (1 - c) * k[i] * k[j];
  const double shift[3] = {box.diagonal / 2, -box.diagonal / 4, box.diagonal / 8};
  Mesh out = mesh;
  for (Vertex_index v : out.vertices()) {
    const Vector_3 d = out.point(v) - box.centre;
    double p[3];
    for (int i = 0; i < 3; ++i) p[i] = box.centre[i] + shift[i] + r[i][0] * d.x() + r[i][1] * d.y() + r[i][2] * d.z();
    out.point(v) = Point_3(p[0], p[1], p[2]);
  }
  return out;
}

}  // namespace ism::experiments
