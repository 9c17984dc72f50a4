#include "algorithms/partition/stretch_lower_bound.h"

#include <CGAL/Polygon_mesh_processing/measure.h>

#include <cmath>
#include <limits>
#include <vector>

#include "kernel/error.h"

namespace ism {

double partition_stretch_lower_bound(const MeshPartition& partition) {
  const std::size_t patches = partition.patches.size();
  std::vector<double> area[2] = {std::vector<double>(patches, 0.0), std::vector<double>(patches, 0.0)};
  double total[2] = {0, 0};
  for (int s = 0; s < 2; ++s) {
    const PartitionSide& side = partition.side[s];
    for (Face_index f : side.refined.faces()) {
      const int patch = side.face_patch.at(f.idx());
      if (patch < 0 || static_cast<std::size_t>(patch) >= patches)
        throw PreconditionError("partition_stretch_lower_bound: a refined face is in no patch");
      const double a = CGAL::to_double(CGAL::Polygon_mesh_processing::face_area(f, side.refined));
      area[s][static_cast<std::size_t>(patch)] += a;
      total[s] += a;
    }
  }
  double energy = 0;
  for (std::size_t p = 0; p < patches; ++p) {
    const double a = area[0][p] / total[0], b = area[1][p] / total[1];
    if (!(a > 0 && b > 0)) return std::numeric_limits<double>::infinity();
    energy += (b * b / a + a * a / b) / 2;
  }
  return std::sqrt(energy);
}

}  // namespace ism
