// Edge weights of the linear disk maps (Alexa 2002, sections 3.1.1-3.1.3; Kanai et
// al. 2000, equation 2): interior vertex i is placed where
//     sum_j w_ij (u_i - u_j) = 0,
// so u_i is the convex (or affine) combination of its neighbours with weights
// w_ij / sum_j w_ij. Weights are indexed by halfedge h, with i = source(h) and
// j = target(h); they need not be symmetric.
#pragma once

#include <string>
#include <vector>

#include "kernel/mesh.h"

namespace ism {

enum class WeightScheme {
  uniform,     // Tutte's barycentric map: w_ij = 1
  floater,     // Floater's shape-preserving weights (averaged local polar maps)
  cotangent,   // discrete harmonic: cot(alpha_ij) + cot(beta_ij); may be negative
  eck,         // Eck et al.'s spring constants as Kanai writes them (kappa_ij)
  mean_value,  // Floater's mean value coordinates: (tan(d/2) + tan(g/2)) / |v_i - v_j|
};

const char* to_string(WeightScheme scheme);

// Whether w_ij = w_ji for every edge, so the system is symmetric positive definite.
bool is_symmetric(WeightScheme scheme);

struct EdgeWeights {
  std::vector<double> weight;  // per halfedge index
  // Interior vertices where the scheme is undefined (e.g. Floater's local polar map
  // has an angle of pi or more) and uniform weights were used instead.
  std::size_t vertices_with_uniform_fallback = 0;
};

EdgeWeights edge_weights(const Mesh& mesh, WeightScheme scheme);

// The scheme's weights averaged over each edge's two halfedges (unchanged when the
// scheme is symmetric): for maps that need w_ij = w_ji, such as the torus and sphere
// maps, which have no fixed boundary.
std::vector<double> symmetrized_edge_weights(const Mesh& mesh, WeightScheme scheme);

}  // namespace ism
