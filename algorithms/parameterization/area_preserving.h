// Gregory et al.'s area-preserving divide-and-conquer disk map (Alexa 2002, section
// 3.1.4): a patch whose boundary is already placed on a convex polygon is cut along
// a shortest interior path between two roughly diametrical boundary vertices; the
// path is mapped to the straight chord between them (by arc length), and of the
// candidate paths the one whose split of surface area best matches the chord's split
// of polygon area is kept. Both halves are convex and are treated the same way until
// no interior vertex is left.
//
// Where the transcript is vague we choose: candidates are up to eight end vertices
// spread over the middle half of the boundary opposite the start vertex; a chord
// must leave boundary vertices strictly on both sides (decided exactly), so that
// both halves have positive area; a patch that admits no such chord is finished by
// a uniform (Tutte) solve with its boundary fixed, which is valid on a convex
// polygon.
#pragma once

#include <vector>

#include "kernel/kernels.h"
#include "kernel/mesh.h"

namespace ism {

// \pre fixed[v] holds the position of every vertex with is_fixed[v] (the boundary on a
//      convex polygon, counterclockwise); the mesh is a topological disk.
std::vector<Point_2> area_preserving_map(const Mesh& mesh, const std::vector<Point_2>& fixed,
                                         const std::vector<bool>& is_fixed);

}  // namespace ism
