// Point location in a certified sphere embedding (validation/embedding_certificate.h):
// which face's cone holds a direction. Every face is a positive spherical triangle and
// the faces cover the sphere once, so every direction lies in a closed cone, decided
// exactly (orientation_3_origin on the embedding's doubles and the query's).
//
// A visibility walk from the face found last: queries in scan order (geometry image
// pixels, subdivision vertices) are near each other, so a walk takes a few steps. The
// edge to leave by is tried in a rotating order, which keeps the walk from cycling on
// non-Delaunay triangulations (Devillers, Pion and Teillaud 2002, "Walking in a
// triangulation"); after 3F steps it gives up and scans every face.
#pragma once

#include <vector>

#include "algorithms/remesh/surface_sample.h"
#include "kernel/mesh.h"

namespace ism {

class SphereLocator {
 public:
  // \pre xyz is a sphere embedding of the closed genus-0 mesh that certifies.
  SphereLocator(const Mesh& mesh, const std::vector<Point_3>& xyz);

  // The face whose closed cone contains `direction` (any nonzero vector), with the
  // direction's central-projection barycentric weights in it.
  SurfaceSample locate(const Point_3& direction);

 private:
  bool contains(Face_index f, const Point_3& q) const;
  SurfaceSample weights_in(Face_index f, const Point_3& q) const;

  const Mesh& mesh_;
  const std::vector<Point_3>& xyz_;
  Face_index last_;
  unsigned turn_ = 0;
};

}  // namespace ism
