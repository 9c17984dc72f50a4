// The ground truth of a stress pair (docs/stress.md): B is a modified copy of A, so
// every vertex of each mesh has a known partner point on the other. The map's image of
// each vertex is compared with it.
//
// File format (`.truth`, text, doubles as exact_decimal so they read back bit-identical):
//
//   ism-ground-truth 1 NA NB
//   x y z      NA lines: the true partner on B of vertex i of A, in vertex order
//   x y z      NB lines: the true partner on A of vertex j of B
//
// `#` starts a comment; blank lines are ignored.
#pragma once

#include <string>
#include <vector>

#include "kernel/kernels.h"

namespace ism::experiments {

struct GroundTruth {
  std::vector<Point_3> a_to_b;  // per vertex of A, a point of B
  std::vector<Point_3> b_to_a;  // per vertex of B, a point of A
};

// \throw InputError when the file cannot be written.
void write_ground_truth(const std::string& path, const GroundTruth& truth, const std::vector<std::string>& header = {});

// \throw InputError naming the file and the line when it is malformed, holds a
// non-finite number, or its counts are not `vertices_a` and `vertices_b`.
GroundTruth read_ground_truth(const std::string& path, std::size_t vertices_a, std::size_t vertices_b);

}  // namespace ism::experiments
