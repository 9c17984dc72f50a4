// Local untangling of a planar map: free vertices next to triangles that are not
// strictly positive are moved, one at a time, into the kernel of their star (with
// their neighbours fixed), until every triangle is positive or no move helps. This is
// the repair step after a solve in double left flipped or degenerate triangles.
#pragma once

#include <optional>
#include <vector>

#include "kernel/kernels.h"
#include "kernel/mesh.h"

namespace ism {

// Faces whose image (u(a), u(b), u(c)) is not strictly counterclockwise, exactly.
std::vector<Face_index> non_positive_faces(const Mesh& mesh, const std::vector<Point_2>& uv);

struct UntangleReport {
  std::size_t moves = 0;
  std::size_t rounds = 0;
  std::size_t remaining_non_positive = 0;  // faces still not positive at the end
  std::optional<Face_index> first_remaining;  // a witness, when some remain
};

// \pre uv has one position per vertex; is_fixed marks vertices that must not move.
UntangleReport untangle(const Mesh& mesh, std::vector<Point_2>& uv, const std::vector<bool>& is_fixed,
                        int max_rounds);

}  // namespace ism
