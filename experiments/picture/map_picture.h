// The picture of a certified map (ism picture, and the demo's): a newcomer's view of
// the result without a viewer. Top row: mesh A coloured by its positions (each
// coordinate scaled over A's bounding box, algorithms/transfer position_colors) and
// mesh B coloured by the same colours transferred through the map, so that matching
// colours show matching places. Bottom row: the morph at t = 0, 1/4, 1/2, 3/4 and 1
// along the chosen vertex paths, each vertex in the colour of its place on A. Every
// panel is drawn from the same direction and scaled to fill its square.
#pragma once

#include "algorithms/morph/vertex_paths.h"
#include "kernel/inter_surface_map.h"
#include "kernel/io/write_png.h"

namespace ism {

constexpr int map_picture_frames = 5;

// A 5 panel x 2 panel image, each panel `panel` pixels square. \pre map certified.
io::RgbImage map_picture(const InterSurfaceMap& map, int panel, VertexPathKind paths);

}  // namespace ism
