// What the ISM tests share: the sphere / ellipsoid pair with its 8 features, the
// stretch of a map, and field-by-field equality of two maps' nodes and cells.
#pragma once

#include <cstdint>

#include "algorithms/map/stretch.h"
#include "algorithms/morph/morph.h"
#include "algorithms/partition/feature_input.h"
#include "kernel/inter_surface_map.h"
#include "kernel/mesh.h"
#include "tests/test_paths.h"

namespace ism::test {

struct MeshPair {
  Mesh a, b;
  FeaturePairs features;
};

inline MeshPair sphere_ellipsoid() {
  MeshPair p{read_mesh(shared_mesh("cgal/sphere.off")), read_mesh(shared_mesh("cgal/ellipsoid.off")), {}};
  for (std::uint32_t i = 0; i < 8; ++i) p.features.push_back({i * 19 % 162, i * 19 % 162});
  return p;
}

inline double stretch_of(const InterSurfaceMap& map) {
  const MorphMesh m = morph_mesh(map);
  return map_stretch(m.on_a, m.on_b, m.triangles).symmetric;
}

// The same nodes (places bit for bit) and the same cells in the same order.
inline bool same_map(const InterSurfaceMap& x, const InterSurfaceMap& y) {
  if (x.nodes.size() != y.nodes.size() || x.cell_nodes != y.cell_nodes || x.cell_face_a != y.cell_face_a ||
      x.cell_face_b != y.cell_face_b)
    return false;
  for (std::size_t i = 0; i < x.nodes.size(); ++i) {
    const MapNode &p = x.nodes[i], &q = y.nodes[i];
    if (p.on_a.kind != q.on_a.kind || p.on_a.ids != q.on_a.ids || p.on_a.weights != q.on_a.weights ||
        p.on_b.kind != q.on_b.kind || p.on_b.ids != q.on_b.ids || p.on_b.weights != q.on_b.weights)
      return false;
  }
  return true;
}

}  // namespace ism::test
