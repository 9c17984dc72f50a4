// MapPlace: where a node of an inter-surface map sits on one of its meshes, in the
// map file's terms (docs/map-format.md): the SurfacePoint of kernel/surface_point.h
// written by vertex and face ids of the file's triangle list, with homogeneous double
// weights whose exact quotient IS the point. Decoded only here, so that the builder,
// the certificate, morphs and transfers read a place the same way.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "kernel/mesh_element.h"
#include "kernel/triangle_soup.h"

namespace ism {

// Canonical: weights are finite and strictly positive (a point with a zero weight sits
// on a lower-dimensional element and must be named as that element).
struct MapPlace {
  using Kind = MeshElement::Kind;
  Kind kind = Kind::vertex;
  // vertex: ids[0] = vertex. edge: ids[0], ids[1] = the edge's two vertices, point =
  // (w0 v_ids[0] + w1 v_ids[1]) / (w0 + w1). face: ids[0] = face, point = (w0 c0 + w1 c1
  // + w2 c2) / (w0 + w1 + w2) over the face's corners in the file's order.
  std::array<std::uint32_t, 2> ids{};
  std::array<double, 3> weights{};

  static MapPlace vertex(std::uint32_t v) { return {Kind::vertex, {v, 0}, {1.0, 0.0, 0.0}}; }
  static MapPlace edge(std::uint32_t v0, std::uint32_t v1, double w0, double w1) {
    return {Kind::edge, {v0, v1}, {w0, w1, 0.0}};
  }
  static MapPlace face(std::uint32_t f, double w0, double w1, double w2) { return {Kind::face, {f, 0}, {w0, w1, w2}}; }
};

// The vertices whose weights define a place, and those weights: one vertex (weight 1),
// an edge's two vertices, or a face's three corners in the file's order.
struct WeightedCorners {
  std::array<std::uint32_t, 3> vertices{};
  std::array<double, 3> weights{};
  int count = 0;
};

// \throw std::out_of_range when a face place names no triangle.
WeightedCorners weighted_corners(const MapPlace& place, const std::vector<Triangle>& triangles);

// The place's homogeneous weights over the corners of face `face` (whose corners are
// `corners`, in the file's order), zero on corners that carry none, into `out`; false
// (and `out` zero) when the place does not lie on that closed face.
// Inline and written straight into `out`: the certificate calls it for every node of
// every cell, twice per mesh, and the copies through a returned optional showed as
// stalls in its profile (the whole certificate about 2 % faster without them).
inline bool weights_in_face(const MapPlace& place, const Triangle& corners, std::uint32_t face,
                            std::array<double, 3>& out) {
  out = {0.0, 0.0, 0.0};
  if (place.kind == MapPlace::Kind::face) {
    if (place.ids[0] != face) return false;
    out = place.weights;
    return true;
  }
  const bool edge = place.kind == MapPlace::Kind::edge;
  for (int i = 0; i < (edge ? 2 : 1); ++i) {
    const std::uint32_t v = place.ids[i];
    const int k = corners[0] == v ? 0 : corners[1] == v ? 1 : corners[2] == v ? 2 : 3;
    if (k == 3) {
      out = {0.0, 0.0, 0.0};
      return false;
    }
    out[k] = edge ? place.weights[i] : 1.0;
  }
  return true;
}

// The same, or nothing when the place does not lie on that closed face.
inline std::optional<std::array<double, 3>> weights_in_face(const MapPlace& place, const Triangle& corners,
                                                            std::uint32_t face) {
  std::array<double, 3> out;
  if (!weights_in_face(place, corners, face, out)) return std::nullopt;
  return out;
}

}  // namespace ism
