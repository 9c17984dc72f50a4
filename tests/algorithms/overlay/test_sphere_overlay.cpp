// The exact sphere overlay: a map with itself gives itself back; two different maps
// give a subdivision of the sphere (V - E + F = 2) whose crossings are exactly the
// pairs of arcs that cross (counted by brute force with exact predicates) and whose
// cells lie exactly inside their two faces.
#include <catch2/catch.hpp>

#include <CGAL/Arr_geodesic_arc_on_sphere_traits_2.h>
#include <CGAL/Arr_spherical_topology_traits_2.h>
#include <CGAL/Arrangement_on_surface_2.h>
#include <cmath>
#include <map>

#include "algorithms/morph/interpolation_mesh.h"
#include "algorithms/overlay/overlay.h"
#include "algorithms/parameterization/sphere_map.h"
#include "kernel/io/read_mesh.h"
#include "kernel/predicates.h"
#include "tests/test_paths.h"
#include "validation/embedding_certificate.h"

namespace {

using ism::Orientation;
using ism::Point_3;

struct SphereMapped {
  ism::Mesh mesh;
  std::vector<Point_3> xyz;
};

SphereMapped sphere_mapped(const std::string& file) {
  SphereMapped s{ism::read_mesh(ism::test::shared_mesh(file)), {}};
  s.xyz = ism::map_to_sphere(s.mesh).xyz;
  REQUIRE(ism::certify_sphere_embedding(s.mesh, s.xyz).valid);
  return s;
}

SphereMapped rotated(const SphereMapped& s, double angle) {
  SphereMapped r{s.mesh, {}};
  const double c = std::cos(angle), d = std::sin(angle);
  for (const Point_3& p : s.xyz) {
    // About the z axis, then about the x axis.
    const double x = c * p.x() - d * p.y(), y = d * p.x() + c * p.y(), z = p.z();
    r.xyz.emplace_back(x, c * y - d * z, d * y + c * z);
  }
  REQUIRE(ism::certify_sphere_embedding(r.mesh, r.xyz).valid);
  return r;
}

// Minor arcs a0-a1 and b0-b1 cross in their interiors: each separates the other's
// ends, and the crossing is on the near side (not the antipodal point).
bool arcs_cross(const Point_3& a0, const Point_3& a1, const Point_3& b0, const Point_3& b1) {
  const Orientation s1 = ism::orientation_3_origin(a0, a1, b0), s2 = ism::orientation_3_origin(a0, a1, b1);
  const Orientation s3 = ism::orientation_3_origin(b0, b1, a0), s4 = ism::orientation_3_origin(b0, b1, a1);
  if (s1 == Orientation::zero || s2 == Orientation::zero || s3 == Orientation::zero || s4 == Orientation::zero) return false;
  return s1 != s2 && s3 != s4 && s1 == s4;
}

std::size_t brute_force_crossings(const SphereMapped& a, const SphereMapped& b) {
  std::size_t count = 0;
  for (ism::Edge_index ea : a.mesh.edges()) {
    const ism::Halfedge_index ha = a.mesh.halfedge(ea);
    const Point_3 &a0 = a.xyz[a.mesh.source(ha).idx()], &a1 = a.xyz[a.mesh.target(ha).idx()];
    for (ism::Edge_index eb : b.mesh.edges()) {
      const ism::Halfedge_index hb = b.mesh.halfedge(eb);
      if (arcs_cross(a0, a1, b.xyz[b.mesh.source(hb).idx()], b.xyz[b.mesh.target(hb).idx()])) ++count;
    }
  }
  return count;
}

bool in_closed_spherical_triangle(const SphereMapped& s, std::uint32_t face, const Point_3& p) {
  const auto c = ism::face_corners(ism::Face_index(face), s.mesh);
  for (int k = 0; k < 3; ++k) {
    if (ism::orientation_3_origin(s.xyz[c[k].idx()], s.xyz[c[(k + 1) % 3].idx()], p) == Orientation::negative) return false;
  }
  return true;
}

void check_sphere_overlay(const SphereMapped& a, const SphereMapped& b) {
  const ism::MutualTessellation m = ism::overlay_sphere({a.mesh, a.xyz}, {b.mesh, b.xyz});
  const long long chi = static_cast<long long>(m.nodes.size()) - static_cast<long long>(m.edges) +
                        static_cast<long long>(m.cells.size());
  CHECK(chi == 2);
  CHECK(m.crossings > 0);  // two different maps always cross somewhere
  CHECK(m.crossings == brute_force_crossings(a, b));
  std::size_t shared = 0;
  for (const ism::MeshPlace& p : m.a_vertex_in_b) shared += (p.kind == ism::MeshPlace::Kind::vertex);
  CHECK(m.nodes.size() == a.mesh.number_of_vertices() + b.mesh.number_of_vertices() - shared + m.crossings);
  // Every cell is a strictly convex spherical polygon, counterclockwise seen from
  // outside (exact directions of its corners, crossings included), and its corners
  // that are vertices of A or B lie in the cell's two faces.
  const auto det = [](const std::array<ism::Exact_rational, 3>& u, const std::array<ism::Exact_rational, 3>& v,
                      const std::array<ism::Exact_rational, 3>& w) -> ism::Exact_rational {
    return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
  };
  for (const ism::TessellationCell& cell : m.cells) {
    CHECK(cell.node_count >= 3);
    const ism::CellNodes nodes = m.nodes_of(cell);
    const std::size_t n = nodes.size();
    for (std::size_t k = 0; k < n; ++k) {
      CHECK(det(ism::exact_direction(m, m.nodes[nodes[k]]), ism::exact_direction(m, m.nodes[nodes[(k + 1) % n]]),
                ism::exact_direction(m, m.nodes[nodes[(k + 2) % n]])) >= 0);
    }
    for (std::uint32_t n : nodes) {
      const ism::TessellationNode& node = m.nodes[n];
      const ism::MeshPlace* vertex = node.on_a.kind == ism::MeshPlace::Kind::vertex ? &node.on_a
                                     : node.on_b.kind == ism::MeshPlace::Kind::vertex ? &node.on_b : nullptr;
      if (!vertex) continue;
      const Point_3& p = vertex == &node.on_a ? a.xyz[vertex->corners[0]] : b.xyz[vertex->corners[0]];
      CHECK(in_closed_spherical_triangle(a, cell.face_a, p));
      CHECK(in_closed_spherical_triangle(b, cell.face_b, p));
    }
  }
}

// CGAL's arrangement of all arcs of both maps on the sphere (geodesic arcs, exact
// kernel): its vertex, edge and face counts.
std::array<std::size_t, 3> cgal_sphere_counts(const SphereMapped& a, const SphereMapped& b) {
  using Traits = CGAL::Arr_geodesic_arc_on_sphere_traits_2<ism::Exact_kernel>;
  using Topology = CGAL::Arr_spherical_topology_traits_2<Traits>;
  using Arrangement = CGAL::Arrangement_on_surface_2<Traits, Topology>;
  Traits traits;
  auto point = traits.construct_point_2_object();  // call operators are not const
  auto curve = traits.construct_curve_2_object();
  std::vector<Traits::Curve_2> arcs;
  for (const SphereMapped* s : {&a, &b}) {
    for (ism::Edge_index e : s->mesh.edges()) {
      const ism::Halfedge_index h = s->mesh.halfedge(e);
      const Point_3& p = s->xyz[s->mesh.source(h).idx()];
      const Point_3& q = s->xyz[s->mesh.target(h).idx()];
      using FT = ism::Exact_kernel::FT;
      arcs.push_back(curve(point(FT(p.x()), FT(p.y()), FT(p.z())), point(FT(q.x()), FT(q.y()), FT(q.z()))));
    }
  }
  Arrangement arrangement(&traits);
  CGAL::insert(arrangement, arcs.begin(), arcs.end());
  return {arrangement.number_of_vertices(), arrangement.number_of_edges(), arrangement.number_of_faces()};
}

}  // namespace

TEST_CASE("sphere overlays match CGAL's arrangement of geodesic arcs", "[algorithms][overlay][sphere][shared]") {
  const SphereMapped sphere = sphere_mapped("cgal/sphere.off");
  const SphereMapped ellipsoid = sphere_mapped("cgal/ellipsoid.off");
  const SphereMapped knight = sphere_mapped("libigl-tutorial-data/decimated-knight.off");
  const SphereMapped turned = rotated(sphere, 0.3);
  for (const auto& [a, b] : {std::make_pair(&sphere, &ellipsoid), std::make_pair(&sphere, &sphere),
                             std::make_pair(&knight, &sphere), std::make_pair(&turned, &sphere)}) {
    const ism::MutualTessellation m = ism::overlay_sphere({a->mesh, a->xyz}, {b->mesh, b->xyz});
    const auto cgal = cgal_sphere_counts(*a, *b);
    CHECK(m.nodes.size() == cgal[0]);
    CHECK(m.edges == cgal[1]);
    CHECK(m.cells.size() == cgal[2]);
  }
}

TEST_CASE("a sphere map overlaid with itself gives itself back", "[algorithms][overlay][sphere]") {
  const SphereMapped s = sphere_mapped("cgal/sphere.off");
  const ism::MutualTessellation m = ism::overlay_sphere({s.mesh, s.xyz}, {s.mesh, s.xyz});
  CHECK(m.nodes.size() == s.mesh.number_of_vertices());
  CHECK(m.edges == s.mesh.number_of_edges());
  CHECK(m.cells.size() == s.mesh.number_of_faces());
  CHECK(m.crossings == 0);
  for (const ism::TessellationCell& c : m.cells) CHECK(c.face_a == c.face_b);
}

TEST_CASE("sphere overlays of different maps subdivide the sphere exactly", "[algorithms][overlay][sphere][shared]") {
  const SphereMapped sphere = sphere_mapped("cgal/sphere.off");
  const SphereMapped ellipsoid = sphere_mapped("cgal/ellipsoid.off");
  const SphereMapped knight = sphere_mapped("libigl-tutorial-data/decimated-knight.off");
  check_sphere_overlay(sphere, ellipsoid);
  check_sphere_overlay(sphere, rotated(sphere, 0.3));
  check_sphere_overlay(knight, sphere);
  check_sphere_overlay(rotated(knight, 1.1), knight);
}

TEST_CASE("the sphere interpolation mesh is closed and keeps both meshes' vertices", "[algorithms][overlay][sphere][shared]") {
  const SphereMapped sphere = sphere_mapped("cgal/sphere.off");
  const SphereMapped knight = sphere_mapped("libigl-tutorial-data/decimated-knight.off");
  const ism::MutualTessellation m = ism::overlay_sphere({knight.mesh, knight.xyz}, {sphere.mesh, sphere.xyz});
  const ism::InterpolationMesh merged = ism::sphere_interpolation_mesh(m, knight.mesh, sphere.mesh);
  for (ism::Vertex_index v : knight.mesh.vertices()) CHECK(merged.on_a[m.node_of_a_vertex[v.idx()]] == knight.mesh.point(v));
  for (ism::Vertex_index v : sphere.mesh.vertices()) CHECK(merged.on_b[m.node_of_b_vertex[v.idx()]] == sphere.mesh.point(v));
  // A closed triangulation of the sphere: every edge in exactly two triangles, chi = 2.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (const ism::Triangle& t : merged.triangles) {
    for (int k = 0; k < 3; ++k) ++uses[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}];
  }
  for (const auto& [edge, count] : uses) CHECK(count == 2);
  CHECK(static_cast<long long>(merged.on_a.size()) - static_cast<long long>(uses.size()) +
            static_cast<long long>(merged.triangles.size()) == 2);
}

TEST_CASE("vertices inside faces of the other sphere map have exact central-projection weights",
          "[algorithms][overlay][sphere][shared]") {
  const SphereMapped sphere = sphere_mapped("cgal/sphere.off");
  const SphereMapped knight = sphere_mapped("libigl-tutorial-data/decimated-knight.off");
  const ism::MutualTessellation m = ism::overlay_sphere({sphere.mesh, sphere.xyz}, {knight.mesh, knight.xyz});
  std::size_t in_faces = 0;
  for (std::uint32_t v = 0; v < m.b_vertex_in_a.size(); ++v) {
    const ism::MeshPlace& place = m.b_vertex_in_a[v];
    if (place.kind != ism::MeshPlace::Kind::face) continue;
    ++in_faces;
    const Point_3& p = knight.xyz[v];
    const std::array<ism::Exact_rational, 3> r{p.x(), p.y(), p.z()};
    const auto w = ism::exact_sphere_face_weights(m, place, 0, r);
    CHECK(w[0] + w[1] + w[2] == 1);
    std::array<ism::Exact_rational, 3> q{0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      CHECK(w[k] > 0);
      const Point_3& s = sphere.xyz[place.corners[k]];
      q[0] += w[k] * ism::Exact_rational(s.x());
      q[1] += w[k] * ism::Exact_rational(s.y());
      q[2] += w[k] * ism::Exact_rational(s.z());
    }
    // The weighted point lies on the vertex's ray: q x r = 0 and q . r > 0.
    CHECK(q[1] * r[2] - q[2] * r[1] == 0);
    CHECK(q[2] * r[0] - q[0] * r[2] == 0);
    CHECK(q[0] * r[1] - q[1] * r[0] == 0);
    CHECK(q[0] * r[0] + q[1] * r[1] + q[2] * r[2] > 0);
  }
  CHECK(in_faces > 400);
}
