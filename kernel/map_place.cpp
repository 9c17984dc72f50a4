#include "kernel/map_place.h"

namespace ism {

WeightedCorners weighted_corners(const MapPlace& place, const std::vector<Triangle>& triangles) {
  WeightedCorners out;
  switch (place.kind) {
    case MapPlace::Kind::vertex:
      out.vertices = {place.ids[0], 0, 0};
      out.weights = {1.0, 0.0, 0.0};
      out.count = 1;
      break;
    case MapPlace::Kind::edge:
      out.vertices = {place.ids[0], place.ids[1], 0};
      out.weights = {place.weights[0], place.weights[1], 0.0};
      out.count = 2;
      break;
    case MapPlace::Kind::face: {
      const Triangle& t = triangles.at(place.ids[0]);
      out.vertices = {t[0], t[1], t[2]};
      out.weights = place.weights;
      out.count = 3;
      break;
    }
  }
  return out;
}

std::optional<std::array<double, 3>> weights_in_face(const MapPlace& place, const Triangle& corners,
                                                     std::uint32_t face) {
  if (place.kind == MapPlace::Kind::face) {
    if (place.ids[0] != face) return std::nullopt;
    return place.weights;
  }
  std::array<double, 3> out{0.0, 0.0, 0.0};
  const int count = place.kind == MapPlace::Kind::edge ? 2 : 1;
  for (int i = 0; i < count; ++i) {
    int k = 0;
    while (k < 3 && corners[k] != place.ids[i]) ++k;
    if (k == 3) return std::nullopt;
    out[k] = place.kind == MapPlace::Kind::vertex ? 1.0 : place.weights[i];
  }
  return out;
}

}  // namespace ism
