#include "algorithms/overlay/interpolation_mesh.h"

namespace ism {
namespace {

using Q = Exact_rational;

Q det(const std::pair<Q, Q>& a, const std::pair<Q, Q>& b, const std::pair<Q, Q>& c) {
  return (b.first - a.first) * (c.second - a.second) - (b.second - a.second) * (c.first - a.first);
}

// The 3D point with exact weights w over the face corners c, rounded once.
Point_3 weighted_point(const Mesh& mesh, const std::array<Vertex_index, 3>& c, const std::array<Q, 3>& w) {
  Q x = 0, y = 0, z = 0;
  for (int k = 0; k < 3; ++k) {
    const Point_3& p = mesh.point(c[k]);
    x += w[k] * Q(p.x());
    y += w[k] * Q(p.y());
    z += w[k] * Q(p.z());
  }
  return {round_to_double(x), round_to_double(y), round_to_double(z)};
}

// The 3D point (1 - t) c0 + t c1 on an edge place, rounded once.
Point_3 point_on_edge(const Mesh& mesh, const MeshPlace& place, const Q& t) {
  const Point_3& p = mesh.point(Vertex_index(place.corners[0]));
  const Point_3& q = mesh.point(Vertex_index(place.corners[1]));
  return {round_to_double(Q(p.x()) + t * (Q(q.x()) - Q(p.x()))), round_to_double(Q(p.y()) + t * (Q(q.y()) - Q(p.y()))),
          round_to_double(Q(p.z()) + t * (Q(q.z()) - Q(p.z())))};
}

// The surface point of an exact domain position inside (or on) face `face` of a mesh.
Point_3 on_surface(const Mesh& mesh, const std::vector<Point_2>& uv, std::uint32_t face, const std::pair<Q, Q>& p) {
  const auto c = face_corners(Face_index(face), mesh);
  std::array<std::pair<Q, Q>, 3> corner;
  for (int k = 0; k < 3; ++k) corner[k] = {Q(uv[c[k].idx()].x()), Q(uv[c[k].idx()].y())};
  const Q whole = det(corner[0], corner[1], corner[2]);
  const std::array<Q, 3> w{det(corner[1], corner[2], p) / whole, det(corner[2], corner[0], p) / whole,
                           det(corner[0], corner[1], p) / whole};
  return weighted_point(mesh, c, w);
}

// A node's position on one surface, from its combinatorial place there.
Point_3 node_on_surface(const MutualTessellation& m, const TessellationNode& node, int side, const Mesh& mesh) {
  const MeshPlace& place = side == 0 ? node.on_a : node.on_b;
  if (place.kind == MeshPlace::Kind::vertex) return mesh.point(Vertex_index(place.corners[0]));
  if (place.kind == MeshPlace::Kind::edge) {
    const Q t = exact_edge_parameter(m, node, side);
    return point_on_edge(mesh, place, t);
  }
  return on_surface(mesh, side == 0 ? m.uv_a : m.uv_b, place.element, exact_position(m, node));
}

using Q3 = std::array<Q, 3>;
Q3 rational(const Point_3& p) { return {Q(p.x()), Q(p.y()), Q(p.z())}; }
Q det3(const Q3& a, const Q3& b, const Q3& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}

// The surface point whose sphere image is the ray r, inside face `face` of mesh
// `side`: the central-projection weights applied to the face's 3D corners.
Point_3 surface_of_ray(const MutualTessellation& m, int side, const Mesh& mesh, std::uint32_t face, const Q3& r) {
  const auto c = face_corners(Face_index(face), mesh);
  MeshPlace place;
  place.kind = MeshPlace::Kind::face;
  place.element = face;
  place.corners = {c[0].idx(), c[1].idx(), c[2].idx()};
  const std::array<Q, 3> w = exact_sphere_face_weights(m, place, side, r);
  return weighted_point(mesh, c, w);
}

// The surface point of a sphere-overlay node on one mesh.
Point_3 sphere_node_on_surface(const MutualTessellation& m, const TessellationNode& node, int side, const Mesh& mesh) {
  const MeshPlace& place = side == 0 ? node.on_a : node.on_b;
  if (place.kind == MeshPlace::Kind::vertex) return mesh.point(Vertex_index(place.corners[0]));
  const Q3 r = exact_direction(m, node);
  if (place.kind == MeshPlace::Kind::face) return surface_of_ray(m, side, mesh, place.element, r);
  return point_on_edge(mesh, place, exact_sphere_edge_parameter(m, node, side));
}

}  // namespace

// Triangulates every cell into `out`: a fan from its first corner when all its
// corners turn strictly left (`left_turn`, exact), otherwise a fan from a vertex at its
// centroid, which `add_centroid(cell)` appends to `out` and returns.
template <class Position, class LeftTurn, class AddCentroid>
void triangulate_cells(const MutualTessellation& m, const std::vector<Position>& position, LeftTurn left_turn,
                       AddCentroid add_centroid, InterpolationMesh& out) {
  for (const TessellationCell& cell : m.cells) {
    const std::size_t n = cell.nodes.size();
    bool strictly_convex = true;
    for (std::size_t k = 0; k < n && strictly_convex; ++k) {
      strictly_convex = left_turn(position[cell.nodes[k]], position[cell.nodes[(k + 1) % n]], position[cell.nodes[(k + 2) % n]]);
    }
    if (strictly_convex) {
      for (std::size_t k = 1; k + 1 < n; ++k) out.triangles.push_back({cell.nodes[0], cell.nodes[k], cell.nodes[k + 1]});
      continue;
    }
    const std::uint32_t index = add_centroid(cell);
    ++out.centroids;
    for (std::size_t k = 0; k < n; ++k) out.triangles.push_back({index, cell.nodes[k], cell.nodes[(k + 1) % n]});
  }
}

InterpolationMesh sphere_interpolation_mesh(const MutualTessellation& m, const Mesh& mesh_a, const Mesh& mesh_b) {
  InterpolationMesh out;
  std::vector<Q3> direction(m.nodes.size());
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    direction[i] = exact_direction(m, m.nodes[i]);
    out.on_a.push_back(sphere_node_on_surface(m, m.nodes[i], 0, mesh_a));
    out.on_b.push_back(sphere_node_on_surface(m, m.nodes[i], 1, mesh_b));
  }
  const auto left_turn = [](const Q3& a, const Q3& b, const Q3& c) { return det3(a, b, c) > 0; };
  const auto add_centroid = [&](const TessellationCell& cell) {
    // Directions are not normalized: their sum still points inside the convex cell.
    Q3 centre{0, 0, 0};
    for (std::uint32_t v : cell.nodes) {
      for (int k = 0; k < 3; ++k) centre[k] += direction[v][k];
    }
    out.on_a.push_back(surface_of_ray(m, 0, mesh_a, cell.face_a, centre));
    out.on_b.push_back(surface_of_ray(m, 1, mesh_b, cell.face_b, centre));
    return static_cast<std::uint32_t>(out.on_a.size() - 1);
  };
  triangulate_cells(m, direction, left_turn, add_centroid, out);
  return out;
}

InterpolationMesh interpolation_mesh(const MutualTessellation& m, const Mesh& mesh_a, const Mesh& mesh_b) {
  InterpolationMesh out;
  std::vector<std::pair<Q, Q>> position(m.nodes.size());
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    position[i] = exact_position(m, m.nodes[i]);
    out.on_a.push_back(node_on_surface(m, m.nodes[i], 0, mesh_a));
    out.on_b.push_back(node_on_surface(m, m.nodes[i], 1, mesh_b));
  }
  using P = std::pair<Q, Q>;
  const auto left_turn = [](const P& a, const P& b, const P& c) { return det(a, b, c) > 0; };
  const auto add_centroid = [&](const TessellationCell& cell) {
    Q x = 0, y = 0;
    for (std::uint32_t v : cell.nodes) {
      x += position[v].first;
      y += position[v].second;
    }
    const P centre{x / Q(static_cast<int>(cell.nodes.size())), y / Q(static_cast<int>(cell.nodes.size()))};
    out.on_a.push_back(on_surface(mesh_a, m.uv_a, cell.face_a, centre));
    out.on_b.push_back(on_surface(mesh_b, m.uv_b, cell.face_b, centre));
    return static_cast<std::uint32_t>(out.on_a.size() - 1);
  };
  triangulate_cells(m, position, left_turn, add_centroid, out);
  return out;
}

}  // namespace ism
