// Shortening a path on a mesh to a locally shortest geodesic.
//
// A path traced on the Steiner graph (shortest_path.h) is only as straight as the
// graph's points allow: 2-3 % too long with one point per edge, 10 % or more on the
// edge graph. The faces it crosses form a strip; unrolled into the plane, the strip's
// shortest path is found by the funnel algorithm (Lee and Preparata 1984). The result
// is straight inside faces and across edges, and bends only at mesh vertices on the
// strip's sides. Where it bends around a vertex whose angle on the other side is less
// than pi, going around that side is shorter: the strip is rerouted through the
// vertex's other faces and the funnel runs again. This is the vertex "flip" of
// Sharp and Crane's FlipOut (2020), applied to a face strip instead of an intrinsic
// triangulation. At the end every bend has at least pi of angle on both sides: the path
// is a locally shortest geodesic (Polthier and Schmies' condition), the exact
// geodesic whenever the Steiner path was in its neighbourhood.
//
// Distances only: the unrolling and the funnel run in doubles (the funnel's side tests
// are Epick's exact orientation on the unrolled doubles, so it never contradicts
// itself), and nothing here decides the topology of a map or a partition. The
// partition's paths stay the Steiner paths, whose crossings are combinatorial.
#pragma once

#include "algorithms/geodesic/shortest_path.h"

namespace ism {

struct PathShorteningOptions {
  // Funnel passes; each reroutes the strip at every vertex where going around the other
  // side is shorter. Stops earlier when nothing is rerouted or the length stops falling.
  int max_rounds = 200;
};

struct ShortenedPath {
  TracedPath path;  // vertices where it bends, edge points where it crosses
  int rounds = 0;   // funnel passes run
  int flips = 0;    // vertex reroutes made
};

// \pre path is a well-formed TracedPath on `mesh` (points[0] and points.back() are
//      vertices, consecutive points share faces[i], or the edge along[i]); the mesh is
//      a triangle mesh. The result's length is never more than the input's (up to
//      rounding) and its endpoints are the same vertices. Constraints the path was
//      traced under (blocked vertices and edges, sectors) are not kept.
ShortenedPath shorten_path(const Mesh& mesh, const TracedPath& path, const PathShorteningOptions& options = {});

}  // namespace ism
