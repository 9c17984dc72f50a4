#include "algorithms/map/map_builder.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "kernel/error.h"
#include "kernel/mesh_hash.h"
#include "kernel/predicates.h"

namespace ism {
namespace {

using Q = Exact_rational;
constexpr std::uint32_t none = ~std::uint32_t(0);

MapMesh embed(const std::vector<Point_3>& points, const std::vector<Triangle>& triangles) {
  return {points, triangles, mesh_hash(points, triangles)};
}

// A node's homogeneous coordinates in the frame of face f (weights over f's corners),
// as a point for the exact det[u, v, w] predicate. \pre the place is on f's closure.
Point_3 frame_coordinates(const MapPlace& place, const Triangle& face, std::uint32_t face_index) {
  const std::optional<std::array<double, 3>> w = weights_in_face(place, face, face_index);
  if (!w) throw std::logic_error("MapBuilder: a cell's node is not on the cell's face");
  return {(*w)[0], (*w)[1], (*w)[2]};
}

// A hash of a node's fields (not of the struct, whose padding is indeterminate), and
// their equality, bit for bit.
std::uint64_t node_hash(const MapNode& node) {
  std::uint64_t h = 0x9E3779B97F4A7C15ull;
  const auto mix = [&h](std::uint64_t x) {
    h ^= x + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    h *= 0xff51afd7ed558ccdull;
  };
  for (const MapPlace* place : {&node.on_a, &node.on_b}) {
    mix(static_cast<std::uint64_t>(place->kind));
    mix(std::uint64_t(place->ids[0]) << 32 | place->ids[1]);
    for (double w : place->weights) {
      std::uint64_t bits;
      std::memcpy(&bits, &w, sizeof bits);
      mix(bits);
    }
  }
  h ^= h >> 29;
  return h == ~std::uint64_t(0) ? 0 : h;  // all ones is KeyIndexMap's empty slot
}

bool same_place(const MapPlace& p, const MapPlace& q) {
  return p.kind == q.kind && p.ids == q.ids && std::memcmp(p.weights.data(), q.weights.data(), sizeof p.weights) == 0;
}

}  // namespace

bool lies_on_face(const ExactSurfacePoint::InFace& p, std::uint32_t face, const std::vector<Triangle>& triangles) {
  const Triangle& frame = triangles.at(face);
  const Triangle& from = triangles.at(p.face.idx());
  for (int j = 0; j < 3; ++j)
    if (CGAL::sign(p.weights[j]) != 0 && std::find(frame.begin(), frame.end(), from[j]) == frame.end()) return false;
  return true;
}

void add_exact(Exact_rational& sum, const Exact_rational& term) {
  if (CGAL::sign(sum) == 0) sum = term;
  else sum += term;
}

void add_scaled(ExactSurfacePoint::InFace& out, const ExactSurfacePoint::InFace& p, const Exact_rational& scale,
                const std::vector<Triangle>& triangles) {
  const Triangle& frame = triangles.at(out.face.idx());
  const Triangle& from = triangles.at(p.face.idx());
  for (int j = 0; j < 3; ++j) {
    if (CGAL::sign(p.weights[j]) == 0) continue;
    const auto slot = std::find(frame.begin(), frame.end(), from[j]);
    if (slot == frame.end()) throw PreconditionError("a place does not lie on the face it is written in");
    // No rational product by one (most places sit on original vertices, weight one).
    Exact_rational& w = out.weights[slot - frame.begin()];
    if (p.weights[j] == 1) add_exact(w, scale);
    else add_exact(w, scale * p.weights[j]);
  }
}

MapBuilder::MapBuilder(const std::vector<Point_3>& points_a, const std::vector<Triangle>& triangles_a,
                       const std::vector<Point_3>& points_b, const std::vector<Triangle>& triangles_b) {
  map_.mesh_a = embed(points_a, triangles_a);
  map_.mesh_b = embed(points_b, triangles_b);
}

namespace {

// The canonical place of weights over face `face` (corners `corners`) that are zero
// where sign[k] == 0 and positive elsewhere, where rounded(k) is weight k rounded.
template <class Rounded>
MapPlace canonical_place(const Triangle& corners, std::uint32_t face, const std::array<int, 3>& sign,
                         const Rounded& rounded) {
  std::array<int, 3> nonzero{};
  int count = 0;
  for (int k = 0; k < 3; ++k)
    if (sign[k] > 0) nonzero[count++] = k;
  if (count == 1) return MapPlace::vertex(corners[nonzero[0]]);
  if (count == 2) {
    // Edges are written with the smaller vertex first, so the same point reached from
    // either face gets the same text.
    int first = nonzero[0], second = nonzero[1];
    if (corners[first] > corners[second]) std::swap(first, second);
    return MapPlace::edge(corners[first], corners[second], rounded(first), rounded(second));
  }
  return MapPlace::face(face, rounded(0), rounded(1), rounded(2));
}

}  // namespace

std::optional<MapPlace> rounded_canonical_place(std::uint32_t face, const std::array<BoundedReal, 3>& weights,
                                                const std::vector<Triangle>& triangles) {
  std::array<int, 3> sign{};
  std::array<double, 3> value{};
  int count = 0;
  for (int k = 0; k < 3; ++k) {
    if (weights[k].is_exact_zero()) continue;
    if (!weights[k].certainly_positive()) return std::nullopt;
    sign[k] = 1;
    ++count;
  }
  if (count == 0) return std::nullopt;
  if (count > 1)  // a vertex's one weight is not written
    for (int k = 0; k < 3; ++k) {
      if (sign[k] == 0) continue;
      const std::optional<double> r = weights[k].rounded();
      if (!r) return std::nullopt;
      value[k] = *r;
    }
  return canonical_place(triangles.at(face), face, sign, [&](int k) { return value[k]; });
}

MapPlace MapBuilder::canonical(const ExactSurfacePoint::InFace& place, const std::vector<Triangle>& triangles) const {
  std::array<int, 3> sign{};
  int count = 0;
  for (int k = 0; k < 3; ++k) {
    sign[k] = CGAL::sign(place.weights[k]);
    if (sign[k] < 0) throw PreconditionError("MapBuilder: negative place weight");
    count += sign[k];
  }
  if (count == 0) throw PreconditionError("MapBuilder: place weights are all zero");
  return canonical_place(triangles.at(place.face.idx()), place.face.idx(), sign,
                         [&](int k) { return round_to_double(place.weights[k]); });
}

std::uint32_t MapBuilder::add_node(const ExactSurfacePoint::InFace& on_a, const ExactSurfacePoint::InFace& on_b) {
  ++nodes_exact_;
  return insert(MapNode{canonical(on_a, map_.mesh_a.triangles), canonical(on_b, map_.mesh_b.triangles)});
}

std::uint32_t MapBuilder::add_node(const MapNode& node) {
  ++nodes_filtered_;
  return insert(node);
}

std::uint32_t MapBuilder::insert(const MapNode& node) {
  // A rounded weight can underflow to zero only for absurdly small exact weights; such
  // a place is not canonical and the certificate would refuse it, so say so here.
  for (const MapPlace* place : {&node.on_a, &node.on_b})
    for (int k = 0; k < (place->kind == MapPlace::Kind::face ? 3 : place->kind == MapPlace::Kind::edge ? 2 : 0); ++k)
      if (!(place->weights[k] > 0.0)) throw PreconditionError("MapBuilder: a place weight rounds to zero");
  // Nodes on tile or cell boundaries are reached from several sides; equal rounded
  // places are one node (places are canonical, so equal points give equal keys).
  // WARNING: two exact points that round to the same doubles on both meshes merge
  // too; the cells using both then degenerate and the certificate rejects the map.
  const std::uint32_t fresh = static_cast<std::uint32_t>(map_.nodes.size());
  const auto [first, inserted] = node_by_hash_.try_emplace(node_hash(node), fresh);
  if (!inserted) {
    std::uint32_t i = first;
    for (;; i = next_same_hash_[i]) {
      const MapNode& other = map_.nodes[i];
      if (same_place(other.on_a, node.on_a) && same_place(other.on_b, node.on_b)) return i;
      if (next_same_hash_[i] == none) break;
    }
    next_same_hash_[i] = fresh;  // a different node with the same hash
  }
  next_same_hash_.push_back(none);
  map_.nodes.push_back(node);
  return static_cast<std::uint32_t>(map_.nodes.size() - 1);
}

void MapBuilder::add_cell(std::uint32_t face_a, std::uint32_t face_b, const std::vector<std::uint32_t>& nodes_ccw,
                          std::uint32_t tag) {
  const std::size_t begin = pending_nodes_.size();
  pending_nodes_.insert(pending_nodes_.end(), nodes_ccw.begin(), nodes_ccw.end());
  cells_.push_back({face_a, face_b, tag, begin, pending_nodes_.size()});
}

void MapBuilder::reserve(std::size_t nodes, std::size_t cells, std::size_t corners) {
  map_.nodes.reserve(nodes);
  next_same_hash_.reserve(nodes);
  node_by_hash_.reserve(nodes);
  cells_.reserve(cells);
  pending_nodes_.reserve(corners);
}

bool MapBuilder::fan_is_positive(const PendingCell& cell, std::size_t first) const {
  const std::size_t n = cell.end - cell.begin;
  const std::uint32_t* nodes = pending_nodes_.data() + cell.begin;
  for (int side = 0; side < 2; ++side) {
    const Triangle& face = side == 0 ? map_.mesh_a.triangles[cell.face_a] : map_.mesh_b.triangles[cell.face_b];
    const auto coordinates = [&](std::size_t k) {
      const MapNode& node = map_.nodes[nodes[(first + k) % n]];
      return frame_coordinates(side == 0 ? node.on_a : node.on_b, face, side == 0 ? cell.face_a : cell.face_b);
    };
    const Point_3 apex = coordinates(0);
    for (std::size_t k = 1; k + 1 < n; ++k)
      if (orientation_3_origin(apex, coordinates(k), coordinates(k + 1)) != Orientation::positive) return false;
  }
  return true;
}

InterSurfaceMap MapBuilder::finish(std::string options_json) {
  map_.options_json = std::move(options_json);
  std::vector<std::uint32_t> rotated;
  for (const PendingCell& cell : cells_) {
    const std::size_t n = cell.end - cell.begin;
    // add_node (a centroid split, below) grows map_.nodes only: this view stays valid.
    const std::uint32_t* nodes = pending_nodes_.data() + cell.begin;
    std::size_t first = n;
    for (std::size_t k = 0; k < n && first == n; ++k)
      if (fan_is_positive(cell, k)) first = k;
    if (first < n) {
      rotated.resize(n);
      for (std::size_t k = 0; k < n; ++k) rotated[k] = nodes[(first + k) % n];
      map_.add_cell(cell.face_a, cell.face_b, rotated);
      cell_tags_.push_back(cell.tag);
      continue;
    }
    // Split around the centroid of the rounded nodes, taken exactly: it lies strictly
    // inside the (convex) cell, so inside both of its faces. Any inner point would do;
    // the map is whatever the rounded doubles say, and the certificate checks it.
    std::array<ExactSurfacePoint::InFace, 2> centre{ExactSurfacePoint::InFace{Face_index(cell.face_a), {0, 0, 0}},
                                                    ExactSurfacePoint::InFace{Face_index(cell.face_b), {0, 0, 0}}};
    for (int side = 0; side < 2; ++side) {
      const Triangle& face = side == 0 ? map_.mesh_a.triangles[cell.face_a] : map_.mesh_b.triangles[cell.face_b];
      for (std::size_t k = 0; k < n; ++k) {
        const std::uint32_t node = nodes[k];
        const Point_3 w = frame_coordinates(side == 0 ? map_.nodes[node].on_a : map_.nodes[node].on_b, face,
                                            side == 0 ? cell.face_a : cell.face_b);
        const Q sum = Q(w.x()) + Q(w.y()) + Q(w.z());
        if (CGAL::sign(sum) == 0) throw PreconditionError("MapBuilder: a cell's node is not on its face");
        for (int k = 0; k < 3; ++k) centre[side].weights[k] += Q(w[k]) / sum;
      }
      for (Q& w : centre[side].weights) w /= Q(static_cast<int>(n));
    }
    const std::uint32_t middle = add_node(centre[0], centre[1]);
    for (std::size_t k = 0; k < n; ++k) {
      map_.add_cell(cell.face_a, cell.face_b, {middle, nodes[k], nodes[(k + 1) % n]});
      cell_tags_.push_back(cell.tag);
    }
    ++centroid_splits_;
  }
  cells_.clear();
  pending_nodes_.clear();
  return std::move(map_);
}

}  // namespace ism
