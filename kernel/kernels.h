// The named CGAL kernels of ISM. Which one a function uses is part of its contract.
//
//  - Kernel (Epick): input coordinates are doubles; every predicate (orientation,
//    collinearity, side tests) is exact on those doubles (interval filter, then exact
//    fallback). Constructions return rounded doubles and must never feed a predicate
//    that decides topology.
//  - Exact_kernel (Epeck): lazy exact constructions. Use it where a constructed point
//    (a crossing, a barycentric combination) is tested again later.
//  - Exact_rational: the exact field number type Epeck is built on (GMP's mpq when
//    available); every double converts to it without rounding.
#pragma once

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>

namespace ism {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_2 = Kernel::Point_2;
using Point_3 = Kernel::Point_3;
using Vector_2 = Kernel::Vector_2;
using Vector_3 = Kernel::Vector_3;

using Exact_kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Exact_point_2 = Exact_kernel::Point_2;
using Exact_point_3 = Exact_kernel::Point_3;

using Exact_rational = CGAL::Exact_rational;

// Explicit, named rounding of an exact number to the nearest double: the only way
// exact values leave the exact world (for output geometry and energies).
double round_to_double(const Exact_kernel::FT& x);
double round_to_double(const Exact_rational& x);
Point_3 round_to_double(const Exact_point_3& p);
Point_2 round_to_double(const Exact_point_2& p);

}  // namespace ism
