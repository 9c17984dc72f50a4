// Which of its two partitions ISM keeps when it traced both orders
// (PathOrder::automatic, algorithms/pipeline/map_pipeline.h).
//
// Neither order wins everywhere (docs/ism.md: the longer fixes bust 302 / 314 and hurts
// spot / 381 from 21 landmarks), and no map respecting a partition can have a lower
// stretch than its bound (algorithms/partition/stretch_lower_bound.h). So the longer's
// partition is kept when its bound's excess over 1 is smaller by a tenth (excesses
// within a few per cent of each other, as on 381 / 391 and plane / bird, did not
// predict which final map is better; near 1 the rule still reacts to small
// differences, as on bob / donut, 1.038 against 1.043), otherwise A's; and when one
// fails, the other.
//
// Unless one order refines the meshes into a quarter more vertices than the other: the
// smaller is then kept, bound or not. The tiles, the optimization and the map grow with
// the refined meshes, and where paths wind through a coarse mesh the bound says little
// (3holes / 3torus: 12,347 against 8,408 refined vertices, bounds 1.59 against 2.01;
// the longer's map has 550,243 cells at stretch 217 in 24 s, A's 1,569,580 at 176 in
// 107 s). Every other shared pair's two orders are within 13 % of each other. Five
// pairs of the stress suite change order this way, each to a map with far fewer cells
// and, on four of them, several times less stretch too (docs/ism.md).
#pragma once

#include <cstddef>
#include <limits>

#include "algorithms/pipeline/map_pipeline.h"

namespace ism {

struct TracedPartition {
  bool legal = false;
  double stretch_bound = std::numeric_limits<double>::quiet_NaN();
  std::size_t refined_vertices = 0;  // both refined meshes
};

// PathOrder::longer or PathOrder::a_length (also when neither is legal: A's failure is
// the one reported).
inline PathOrder choose_path_order(const TracedPartition& by_a, const TracedPartition& by_longer) {
  if (!by_longer.legal) return PathOrder::a_length;
  if (!by_a.legal) return PathOrder::longer;
  const std::size_t na = by_a.refined_vertices, nl = by_longer.refined_vertices;
  if (4 * nl > 5 * na) return PathOrder::a_length;  // the longer's refined meshes much larger
  if (5 * nl < 4 * na) return PathOrder::longer;    // ... much smaller
  return by_longer.stretch_bound - 1 < 0.9 * (by_a.stretch_bound - 1) ? PathOrder::longer : PathOrder::a_length;
}

}  // namespace ism
