// Flat-torus parameterization of a closed genus-1 mesh: the base domain of ISM's
// toroidal remeshing and geometry images (Schreiner et al. 2004, slide 28; the torus
// is the unit square with opposite sides glued, R^2 / Z^2).
//
// The map is a Tutte embedding on the torus (Gortler, Gotsman and Thurston 2006,
// "Discrete one-forms on meshes and applications to 3D mesh parameterization"):
//  1. a tree-cotree decomposition (Eppstein 2003) leaves two edges whose loops
//     generate the first homology; two closed integer 1-forms are built dual to them
//     (zero on the tree, one on their own generator, closed on every face);
//  2. a linear solve makes the map harmonic for positive edge weights in the class of
//     those 1-forms: every vertex is the weighted mean of its neighbours' lifts. GGT
//     prove that such a map is an embedding;
//  3. the homology basis is changed by the unimodular matrix that minimizes the
//     weighted Dirichlet energy (Lagrange-Gauss reduction of the 2 x 2 energy form),
//     so the torus is not sheared for nothing, and it is oriented counterclockwise;
//  4. the weights are divided by the map's stretch and the map solved again
//     (Yoshizawa, Belyaev and Seidel 2004), which spreads the squeezed parts out: the
//     flat torus is where geometry images sample, so area distortion costs pixels.
// Doubles round what GGT prove, so the result is certified exactly
// (validation/embedding_certificate.h, certify_torus_embedding); the caller decides
// what an uncertified map is worth.
// The chart's layout is kernel/torus_chart.h.
#pragma once

#include <string>
#include <vector>

#include "algorithms/parameterization/weights.h"
#include "kernel/mesh.h"
#include "kernel/torus_chart.h"

namespace ism {

struct TorusMapOptions {
  // Weights of the harmonic condition. GGT need them positive: uniform (Tutte's) and
  // mean value weights are; cotangent weights may be negative and then fold.
  WeightScheme weights = WeightScheme::mean_value;
  // Rounds of Yoshizawa et al.'s stretch reweighting (0: the plain harmonic map).
  int stretch_rounds = 10;
};

struct TorusMap {
  TorusChart chart;
  double dirichlet_energy = 0;  // of the reduced basis: sum over edges of w |du|^2
  double l2_stretch = 0;        // Sander et al.'s, of chart -> surface; 1 for a scaled isometry
};

// \pre mesh is closed, connected, of genus 1; \throw PreconditionError otherwise.
TorusMap map_to_flat_torus(const Mesh& mesh, const TorusMapOptions& options = {});

}  // namespace ism
