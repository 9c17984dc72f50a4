#include "experiments/runner/truth_error.h"

#include <algorithm>
#include <cmath>

#include "experiments/runner/vertex_images.h"
#include "kernel/error.h"

namespace ism::experiments {
namespace {

// Mean and max of 100 |image_i - truth_i| / diagonal.
std::pair<double, double> error(const std::vector<Point_3>& images, const std::vector<Point_3>& truth, double diagonal) {
  double sum = 0, max = 0;
  for (std::size_t i = 0; i < images.size(); ++i) {
    const double e = 100 * std::sqrt(CGAL::squared_distance(images[i], truth[i])) / diagonal;
    sum += e;
    max = std::max(max, e);
  }
  return {images.empty() ? 0 : sum / static_cast<double>(images.size()), max};
}

}  // namespace

TruthError map_truth_error(const InterSurfaceMap& map, const GroundTruth& truth) {
  if (truth.a_to_b.size() != map.mesh_a.points.size() || truth.b_to_a.size() != map.mesh_b.points.size())
    throw PreconditionError("map_truth_error: the ground truth is for other meshes");
  const VertexImages images = vertex_images(map);
  TruthError e;
  std::tie(e.mean_ab, e.max_ab) = error(images.of_a_on_b, truth.a_to_b, bounding_box_diagonal(map.mesh_b.points));
  std::tie(e.mean_ba, e.max_ba) = error(images.of_b_on_a, truth.b_to_a, bounding_box_diagonal(map.mesh_a.points));
  return e;
}

}  // namespace ism::experiments
