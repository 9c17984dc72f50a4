#include "algorithms/remesh/torus_raster.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "kernel/predicates.h"

namespace ism {

namespace {

long long wrap(long long i, long long m) { return ((i % m) + m) % m; }

}  // namespace

std::vector<SurfaceSample> sample_flat_torus(const Mesh& mesh, const TorusChart& chart, std::size_t m) {
  const long long n = static_cast<long long>(m);
  std::vector<SurfaceSample> samples(m * m);
  std::vector<char> found(m * m, 0);
  std::size_t remaining = m * m;
  const Exact_kernel::FT denominator(static_cast<double>(m));
  for (const Face_index f : mesh.faces()) {
    if (remaining == 0) break;
    const std::array<Exact_point_2, 3> lift = lifted_face(mesh, chart, f);
    std::array<Point_2, 3> p;
    for (int k = 0; k < 3; ++k) p[k] = round_to_double(lift[k]);
    const auto [xmin, xmax] = std::minmax({p[0].x(), p[1].x(), p[2].x()});
    const auto [ymin, ymax] = std::minmax({p[0].y(), p[1].y(), p[2].y()});
    // One grid step of slack: the rounded box only bounds the search, the exact tests decide.
    const long long i0 = static_cast<long long>(std::floor(xmin * n)) - 1,
                    i1 = static_cast<long long>(std::ceil(xmax * n)) + 1;
    const long long j0 = static_cast<long long>(std::floor(ymin * n)) - 1,
                    j1 = static_cast<long long>(std::ceil(ymax * n)) + 1;
    const double twice_area = (p[1].x() - p[0].x()) * (p[2].y() - p[0].y()) -
                              (p[1].y() - p[0].y()) * (p[2].x() - p[0].x());
    for (long long j = j0; j <= j1; ++j) {
      for (long long i = i0; i <= i1; ++i) {
        const std::size_t index = static_cast<std::size_t>(wrap(j, n) * n + wrap(i, n));
        if (found[index]) continue;
        const Exact_point_2 g(Exact_kernel::FT(static_cast<double>(i)) / denominator,
                              Exact_kernel::FT(static_cast<double>(j)) / denominator);
        if (orientation_2(lift[0], lift[1], g) == Orientation::negative ||
            orientation_2(lift[1], lift[2], g) == Orientation::negative ||
            orientation_2(lift[2], lift[0], g) == Orientation::negative)
          continue;
        const double gx = static_cast<double>(i) / n, gy = static_cast<double>(j) / n;
        const auto part = [&](const Point_2& a, const Point_2& b) {
          return std::max(0.0, (b.x() - a.x()) * (gy - a.y()) - (b.y() - a.y()) * (gx - a.x()));
        };
        std::array<double, 3> w{part(p[1], p[2]), part(p[2], p[0]), part(p[0], p[1])};
        const double sum = w[0] + w[1] + w[2];
        if (sum > 0 && twice_area > 0) {
          for (double& x : w) x /= sum;
        } else {
          w = {1.0 / 3, 1.0 / 3, 1.0 / 3};
        }
        samples[index] = {f, w};
        found[index] = 1;
        --remaining;
      }
    }
  }
  if (remaining != 0)
    throw std::logic_error(std::to_string(remaining) + " grid points lie in no face of a torus chart (was it certified?)");
  return samples;
}

}  // namespace ism
