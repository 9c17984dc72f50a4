#include "experiments/picture/map_picture.h"

#include "algorithms/morph/morph.h"
#include "algorithms/transfer/transfer.h"
#include "experiments/picture/render_mesh.h"

namespace ism {
io::RgbImage map_picture(const InterSurfaceMap& map, int panel, VertexPathKind paths) {
  io::RgbImage image = blank_image(map_picture_frames * panel, 2 * panel);
  // Top row: A and B, each centred in half the width.
  const int half = map_picture_frames * panel / 2;
  const std::vector<double> a_colors = position_colors(map.mesh_a);
  render_mesh(image, {0, 0, half, panel}, map.mesh_a.points, map.mesh_a.triangles, a_colors);
  render_mesh(image, {half, 0, map_picture_frames * panel - half, panel}, map.mesh_b.points, map.mesh_b.triangles,
              transfer_vertex_values(map, MapSide::a, a_colors, 3));
  // Bottom row: the morph.
  const MorphMesh morph = morph_mesh(map);
  const std::vector<double> node_colors = position_colors(map.mesh_a, morph.on_a);
  const std::unique_ptr<VertexPaths> path = make_vertex_paths(morph, paths);
  for (int k = 0; k < map_picture_frames; ++k) {
    const double t = static_cast<double>(k) / (map_picture_frames - 1);
    render_mesh(image, {k * panel, panel, panel, panel}, path->frame(t), morph.triangles, node_colors);
  }
  return image;
}

}  // namespace ism
