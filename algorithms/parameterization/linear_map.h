// The linear system of a fixed-boundary disk map: every free vertex i satisfies
// sum_j w_ij (u_i - u_j) = 0 with the fixed vertices' positions as data (Alexa 2002,
// equation 4; Kanai 2000, equation 5). Solved by a sparse direct factorization
// (LDL^T when the weights are symmetric, LU otherwise), then polished by iterative
// refinement with residuals in extended precision, so that the double result is as
// close to the exact solution as the factorization allows.
#pragma once

#include <string>
#include <vector>

#include "algorithms/parameterization/weights.h"
#include "kernel/kernels.h"
#include "kernel/mesh.h"

namespace ism {

struct LinearMapResult {
  std::vector<Point_2> uv;  // per vertex; fixed vertices keep their positions
  bool solved = false;
  std::string failure;      // why not, when !solved
};

// \pre fixed.size() == is_fixed.size() == mesh.number_of_vertices(); every free
//      vertex is connected to a fixed one.
LinearMapResult solve_linear_map(const Mesh& mesh, const EdgeWeights& weights, bool symmetric,
                                 const std::vector<Point_2>& fixed, const std::vector<bool>& is_fixed);

}  // namespace ism
