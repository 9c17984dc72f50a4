// Shapiro and Tal's sphere embedding by simplification (Alexa 2002, section 3.2.2):
// vertices of degree 3, 4 and 5 are removed (in rounds of independent sets, their
// holes re-triangulated) until a base mesh of a few vertices is left; the base is laid on the
// sphere, and the vertices are put back in reverse order, each into the kernel of
// the spherical polygon its neighbours form. Every polygon with at most five corners
// is star-shaped, so a kernel point always exists; each placement is verified with
// exact orientation tests, so the embedding stays valid at every step.
//
// Where the paper is vague we choose: re-triangulate a hole by the fan (or diagonal)
// that adds no existing edge; embed the base (by default the tetrahedron) with a
// caller-given method, certified face by face before use; place each vertex at the
// Chebyshev centre of its kernel cone, found by an exact linear program (the point
// farthest from the polygon's sides, so no sliver is made that a later vertex would
// have to fit into), with gnomonic charts as a second try. Because the hierarchy has
// logarithmic depth, triangles shrink polynomially, not exponentially as in a Tutte
// map of a long tube.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "kernel/kernels.h"
#include "kernel/mesh.h"

namespace ism {

struct SimplificationEmbedding {
  std::vector<Point_3> xyz;  // per vertex on the unit sphere; empty on failure
  std::size_t levels = 0;    // removal rounds
  std::string failure;       // why it stopped, when xyz is empty
};

using BaseEmbedder = std::function<std::vector<Point_3>(const Mesh& base)>;

// \pre mesh is closed, connected, genus 0 and oriented consistently.
SimplificationEmbedding simplification_embedding(const Mesh& mesh, const BaseEmbedder& embed_base,
                                                 std::size_t base_vertices = 4);

}  // namespace ism
