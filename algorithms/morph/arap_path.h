// The as-rigid-as-possible vertex path (Alexa, Cohen-Or and Levin 2000; Alexa 2002,
// section 5.3), adapted to triangulated surfaces as in Poisson shape interpolation:
//
//  - each triangle's ideal transform M_f sends its A-shape to its B-shape, completed
//    in 3D by sending A's normal to B's normal (each scaled by the square root of its
//    triangle's doubled area, so that the normal direction scales like the others);
//  - at time t the triangle should deform by A_f(t) = R_f^t ((1 - t) I + t S_f), its
//    polar decomposition interpolated (algorithms/morph/polar_decomposition.h);
//  - the frame minimizes sum_f area_f |grad_f x - A_f(t)|^2 over the vertex positions
//    x, the gradient taken on A's triangle. Its normal equations are L x = div A(t)
//    with L the cotangent Laplacian of A's shape: one sparse Cholesky factorization
//    for all frames, one back-substitution per frame and coordinate.
//
// One vertex per connected component is pinned to its linear path (the energy sees no
// translation). Triangles that are needles or flat on A (doubled area below 1e-8 of
// their longest edge squared: overlay slivers) carry no energy, since their gradients
// are meaningless; a vertex left with no triangle follows its linear path.
#pragma once

#include <memory>

#include "algorithms/morph/vertex_paths.h"

namespace ism {

// \throw PreconditionError when the system cannot be factorized.
std::unique_ptr<VertexPaths> make_arap_paths(const MorphMesh& morph);

}  // namespace ism
