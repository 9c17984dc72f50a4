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

}  // namespace ism
