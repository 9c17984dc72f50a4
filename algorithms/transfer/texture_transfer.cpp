#include "algorithms/transfer/texture_transfer.h"

#include <algorithm>
#include <map>

#include "algorithms/morph/morph.h"
#include "kernel/error.h"

namespace ism {

TexturedSurface transfer_texture(const InterSurfaceMap& map, bool from_a, const std::vector<Triangle>& source_triangles,
                                 const ObjTexture& texture) {
  const MapMesh& source = from_a ? map.mesh_a : map.mesh_b;
  const MapMesh& target = from_a ? map.mesh_b : map.mesh_a;
  if (source_triangles.size() != source.triangles.size() || texture.corners.size() != source.triangles.size())
    throw PreconditionError("the textured mesh has " + std::to_string(source_triangles.size()) +
                            " triangles, the map's source mesh " + std::to_string(source.triangles.size()));
  for (std::size_t f = 0; f < source_triangles.size(); ++f) {
    std::array<Index, 3> a = source_triangles[f], b = source.triangles[f];
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    if (a != b)
      throw PreconditionError("the textured mesh's face " + std::to_string(f) + " is not the map's face " +
                              std::to_string(f) + " (a different mesh or face order)");
  }
  TexturedSurface out;
  out.points.reserve(map.nodes.size());
  for (const MapNode& node : map.nodes) out.points.push_back(place_position(from_a ? node.on_b : node.on_a, target));
  std::map<std::pair<std::uint32_t, std::uint32_t>, Index> coordinate_of;  // (node, source face) -> coordinate
  const auto coordinate = [&](std::uint32_t node, std::uint32_t face) {
    const auto [it, inserted] = coordinate_of.emplace(std::make_pair(node, face), static_cast<Index>(out.coordinates.size()));
    if (!inserted) return it->second;
    const WeightedCorners c = weighted_corners(from_a ? map.nodes[node].on_a : map.nodes[node].on_b, source.triangles);
    double u = 0, v = 0, sum = 0;
    for (int k = 0; k < c.count; ++k) {
      int corner = -1;
      for (int i = 0; i < 3; ++i)
        if (source_triangles[face][i] == c.vertices[k]) corner = i;
      if (corner < 0)
        throw PreconditionError("the textured mesh's face " + std::to_string(face) + " does not hold map node " +
                                std::to_string(node) + " (a different mesh?)");
      const std::array<double, 2>& t = texture.coordinates[texture.corners[face][corner]];
      u += c.weights[k] * t[0];
      v += c.weights[k] * t[1];
      sum += c.weights[k];
    }
    out.coordinates.push_back({u / sum, v / sum});
    return it->second;
  };
  for (std::size_t cell = 0; cell < map.cell_count(); ++cell) {
    const std::uint32_t face = from_a ? map.cell_face_a[cell] : map.cell_face_b[cell];
    const std::uint32_t begin = map.cell_offsets[cell], end = map.cell_offsets[cell + 1];
    for (std::uint32_t k = begin + 1; k + 1 < end; ++k) {
      const Triangle t{map.cell_nodes[begin], map.cell_nodes[k], map.cell_nodes[k + 1]};
      out.triangles.push_back(t);
      out.corners.push_back({coordinate(t[0], face), coordinate(t[1], face), coordinate(t[2], face)});
    }
  }
  return out;
}

}  // namespace ism
