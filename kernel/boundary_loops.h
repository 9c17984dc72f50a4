// The boundary loops of a mesh as vertex sequences in counterclockwise order: walking
// from one vertex to the next keeps the loop's faces on the left, so a planar map
// that keeps the loop's order maps the boundary counterclockwise.
#pragma once

#include <vector>

#include "kernel/mesh.h"

namespace ism {

// Every boundary loop, each starting at its smallest vertex index; loops are ordered
// by that index. Deterministic for a given mesh.
std::vector<std::vector<Vertex_index>> boundary_loops(const Mesh& mesh);

// The loop rotated so that it starts at `start`. \pre start is on the loop.
std::vector<Vertex_index> rotate_loop_to(const std::vector<Vertex_index>& loop, Vertex_index start);

}  // namespace ism
