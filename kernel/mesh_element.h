// Where a point sits on a triangle mesh, combinatorially: the one element whose
// relative interior holds it. A point located by exact predicates (a trace station, a
// vertex of one mesh found in the other) is known this way before, or instead of, any
// coordinates.
//
// The point types built on it: SurfacePoint (kernel/surface_point.h) adds the point's
// parameters on its element (an edge parameter or face weights, double or exact);
// MeshPlace (kernel/mutual_tessellation.h) adds the element's corner vertices, from
// which a tessellation evaluates the point exactly; MapPlace (kernel/inter_surface_map.h)
// is the map file's form of a SurfacePoint, by vertex ids and homogeneous weights.
#pragma once

#include <cstdint>

namespace ism {

struct MeshElement {
  enum class Kind : std::uint8_t { vertex, edge, face };
  Kind kind = Kind::face;
  // vertex index, the index of one of the edge's halfedges, or face index.
  std::uint32_t index = 0;

  bool operator==(const MeshElement& o) const { return kind == o.kind && index == o.index; }
};

}  // namespace ism
