// The exact planar overlay against CGAL's arrangement of the same segments (exact
// kernel), on random Delaunay triangulations of the unit square and on degenerate
// configurations: every count equal, cells positive and exactly inside their faces,
// areas summing exactly to the square's.
#include <catch2/catch.hpp>

#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <random>
#include <set>

#include "algorithms/morph/interpolation_mesh.h"
#include "algorithms/overlay/boundary_merge.h"
#include "algorithms/overlay/overlay.h"
#include "algorithms/overlay/segment_trace.h"
#include "algorithms/parameterization/disk_map.h"
#include "kernel/boundary_loops.h"
#include "kernel/error.h"
#include "kernel/io/read_mesh.h"
#include "kernel/predicates.h"
#include "tests/mesh_builders.h"
#include "tests/test_paths.h"

namespace {

using Number = ism::Exact_rational;
using ism::Mesh;
using ism::Point_2;

struct Triangulation {
  Mesh mesh;
  std::vector<Point_2> uv;
};

Triangulation delaunay(const std::vector<Point_2>& points) {
  CGAL::Delaunay_triangulation_2<ism::Kernel> dt;
  std::map<Point_2, ism::Vertex_index> index;
  Triangulation t;
  for (const Point_2& p : points) {
    if (index.count(p)) continue;
    index[p] = t.mesh.add_vertex(ism::Point_3(p.x(), p.y(), 0));
    t.uv.push_back(p);
    dt.insert(p);
  }
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
    t.mesh.add_face(index[f->vertex(0)->point()], index[f->vertex(1)->point()], index[f->vertex(2)->point()]);
  }
  return t;
}

// Random points in the open square, the four corners and some exact side points.
std::vector<Point_2> random_square_points(unsigned seed, int interior, int per_side) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Point_2> points{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int k = 0; k < per_side; ++k) {
    points.emplace_back(unit(random), 0);
    points.emplace_back(1, unit(random));
    points.emplace_back(unit(random), 1);
    points.emplace_back(0, unit(random));
  }
  for (int k = 0; k < interior; ++k) points.emplace_back(unit(random), unit(random));
  return points;
}

// n x n squares, each split along one diagonal.
Triangulation grid(int n, bool other_diagonal = false) {
  Triangulation t;
  t.mesh = ism::test::flat_grid(n, other_diagonal ? ~0u : 0u);
  for (ism::Vertex_index v : t.mesh.vertices()) t.uv.emplace_back(t.mesh.point(v).x(), t.mesh.point(v).y());
  return t;
}

// A fan around the centre of the square over `per_side` boundary points per side.
Triangulation fan(int per_side) {
  Triangulation t;
  std::vector<Point_2> ring;
  for (int side = 0; side < 4; ++side) {
    for (int k = 0; k < per_side; ++k) {
      const double s = double(k) / per_side;
      const Point_2 p = side == 0 ? Point_2(s, 0) : side == 1 ? Point_2(1, s) : side == 2 ? Point_2(1 - s, 1) : Point_2(0, 1 - s);
      ring.push_back(p);
    }
  }
  const ism::Vertex_index centre = t.mesh.add_vertex(ism::Point_3(0.5, 0.5, 0));
  t.uv.emplace_back(0.5, 0.5);
  std::vector<ism::Vertex_index> v;
  for (const Point_2& p : ring) {
    v.push_back(t.mesh.add_vertex(ism::Point_3(p.x(), p.y(), 0)));
    t.uv.push_back(p);
  }
  for (std::size_t k = 0; k < v.size(); ++k) t.mesh.add_face(centre, v[k], v[(k + 1) % v.size()]);
  return t;
}

struct Counts {
  std::size_t vertices, edges, bounded_faces;
};

Counts cgal_arrangement_counts(const Triangulation& a, const Triangulation& b) {
  using Traits = CGAL::Arr_segment_traits_2<ism::Exact_kernel>;
  CGAL::Arrangement_2<Traits> arrangement;
  std::vector<Traits::X_monotone_curve_2> segments;
  for (const Triangulation* t : {&a, &b}) {
    for (ism::Edge_index e : t->mesh.edges()) {
      const ism::Halfedge_index h = t->mesh.halfedge(e);
      const Point_2& p = t->uv[t->mesh.source(h).idx()];
      const Point_2& q = t->uv[t->mesh.target(h).idx()];
      segments.emplace_back(ism::Exact_point_2(p.x(), p.y()), ism::Exact_point_2(q.x(), q.y()));
    }
  }
  CGAL::insert(arrangement, segments.begin(), segments.end());
  return {arrangement.number_of_vertices(), arrangement.number_of_edges(), arrangement.number_of_faces() - 1};
}

bool inside_closed_triangle(const Triangulation& t, std::uint32_t face, const Number& u, const Number& v) {
  const auto c = ism::face_corners(ism::Face_index(face), t.mesh);
  for (int k = 0; k < 3; ++k) {
    const Point_2& p = t.uv[c[k].idx()];
    const Point_2& q = t.uv[c[(k + 1) % 3].idx()];
    const Number det = (Number(q.x()) - p.x()) * (v - p.y()) - (Number(q.y()) - p.y()) * (u - p.x());
    if (det < 0) return false;
  }
  return true;
}

std::size_t last_crossings = 0;

// Twice the exact signed area of a cell, from its nodes' exact positions.
Number twice_area(const ism::MutualTessellation& m, const ism::TessellationCell& cell) {
  Number twice = 0;
  const ism::CellNodes nodes = m.nodes_of(cell);
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const auto [pu, pv] = ism::exact_position(m, m.nodes[nodes[k]]);
    const auto [qu, qv] = ism::exact_position(m, m.nodes[nodes[(k + 1) % nodes.size()]]);
    twice += pu * qv - pv * qu;
  }
  return twice;
}

// Checks the overlay's own invariants and returns its counts.
Counts check_overlay(const Triangulation& a, const Triangulation& b) {
  const ism::MutualTessellation m = ism::overlay_planar({a.mesh, a.uv}, {b.mesh, b.uv});
  Number total = 0;
  for (const ism::TessellationCell& cell : m.cells) {
    const Number twice = twice_area(m, cell);
    for (std::uint32_t n : m.nodes_of(cell)) {
      // Every cell corner lies in the cell's face of A and its face of B, exactly.
      const auto [u, v] = ism::exact_position(m, m.nodes[n]);
      CHECK(inside_closed_triangle(a, cell.face_a, u, v));
      CHECK(inside_closed_triangle(b, cell.face_b, u, v));
    }
    CHECK(twice > 0);  // counterclockwise, positive area
    total += twice / 2;
  }
  CHECK(total == 1);  // the cells tile the unit square exactly
  CHECK(m.node_of_a_vertex.size() == a.mesh.number_of_vertices());
  CHECK(m.node_of_b_vertex.size() == b.mesh.number_of_vertices());
  last_crossings = m.crossings;
  return {m.nodes.size(), m.edges, m.cells.size()};
}

void check_against_cgal(const Triangulation& a, const Triangulation& b) {
  const Counts ours = check_overlay(a, b);
  const Counts cgal = cgal_arrangement_counts(a, b);
  CHECK(ours.vertices == cgal.vertices);
  CHECK(ours.edges == cgal.edges);
  CHECK(ours.bounded_faces == cgal.bounded_faces);
}

}  // namespace

TEST_CASE("random Delaunay overlays match CGAL's arrangement", "[algorithms][overlay]") {
  for (unsigned seed = 1; seed <= 12; ++seed) {
    INFO("seed " << seed);
    const Triangulation a = delaunay(random_square_points(seed, 40 + 7 * seed, 2));
    const Triangulation b = delaunay(random_square_points(1000 + seed, 25 + 11 * seed, 3));
    check_against_cgal(a, b);
    CHECK(last_crossings > 100);  // generic position: many proper crossings
  }
}

TEST_CASE("lattice Delaunay overlays, full of coincidences, match CGAL's arrangement", "[algorithms][overlay][degenerate]") {
  // Points snapped to sixteenths: the two meshes share vertices, put vertices on each
  // other's edges, overlap along edges and cross at lattice points, where floating-point
  // walks go wrong (and where every shortcut of the exact walk is taken: faces entered
  // across an edge, ends already located, edges inside one face).
  for (unsigned seed = 1; seed <= 10; ++seed) {
    INFO("seed " << seed);
    std::mt19937 random(seed);
    std::uniform_int_distribution<int> lattice(1, 15);
    std::array<std::vector<Point_2>, 2> points;
    for (int m = 0; m < 2; ++m) {
      points[m] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      for (int k = 1; k < 16; k += 1 + m) {  // A all side points, B every other one
        const double t = k / 16.0;
        points[m].insert(points[m].end(), {Point_2(t, 0), Point_2(1, t), Point_2(t, 1), Point_2(0, t)});
      }
      for (int k = 0; k < 30 + 10 * m; ++k) points[m].emplace_back(lattice(random) / 16.0, lattice(random) / 16.0);
    }
    check_against_cgal(delaunay(points[0]), delaunay(points[1]));
  }
}

TEST_CASE("a grid overlaid with itself gives itself back", "[algorithms][overlay][degenerate]") {
  const Triangulation g = grid(5);
  const ism::MutualTessellation m = ism::overlay_planar({g.mesh, g.uv}, {g.mesh, g.uv});
  CHECK(m.nodes.size() == g.mesh.number_of_vertices());
  CHECK(m.edges == g.mesh.number_of_edges());
  CHECK(m.cells.size() == g.mesh.number_of_faces());
  CHECK(m.crossings == 0);
  for (const ism::TessellationCell& c : m.cells) CHECK(c.face_a == c.face_b);
  for (const ism::MeshPlace& p : m.a_vertex_in_b) CHECK(p.kind == ism::MeshPlace::Kind::vertex);
  check_against_cgal(g, g);
}

TEST_CASE("grids with overlapping lines and crossing diagonals match CGAL", "[algorithms][overlay][degenerate]") {
  check_against_cgal(grid(4), grid(8));         // every coarse edge overlaps fine edges
  check_against_cgal(grid(4), grid(6));         // lines shared at 0, 1/2, 1 only
  check_against_cgal(grid(3), grid(3, true));   // same vertices, crossing diagonals
  check_against_cgal(grid(4), grid(8, true));
}

TEST_CASE("fans sharing their centre match CGAL", "[algorithms][overlay][degenerate]") {
  check_against_cgal(fan(2), fan(3));
  check_against_cgal(fan(4), fan(2));  // every spoke of one lies on a spoke of the other
  check_against_cgal(fan(3), grid(2));  // the grid's vertex (1/2, 1/2) is the fans' centre
}

TEST_CASE("vertices are located exactly in the other mesh", "[algorithms][overlay]") {
  // A 3-grid over a 2-grid: the corners coincide, side and diagonal points fall on
  // coarse edges, two points fall inside coarse faces.
  const Triangulation coarse = grid(2), fine = grid(3);
  const ism::MutualTessellation m = ism::overlay_planar({coarse.mesh, coarse.uv}, {fine.mesh, fine.uv});
  std::size_t shared = 0, on_edges = 0, in_faces = 0;
  for (std::uint32_t v = 0; v < m.b_vertex_in_a.size(); ++v) {
    const ism::MeshPlace& p = m.b_vertex_in_a[v];
    const Point_2& point = fine.uv[v];
    if (p.kind == ism::MeshPlace::Kind::vertex) {
      ++shared;
      CHECK(coarse.uv[p.index] == point);
    } else if (p.kind == ism::MeshPlace::Kind::edge) {
      ++on_edges;
      // (1 - t) c0 + t c1 is the vertex, exactly.
      const Number t = ism::exact_edge_parameter(m, m.nodes[m.node_of_b_vertex[v]], 0);
      CHECK(t > 0);
      CHECK(t < 1);
      const Point_2& c0 = coarse.uv[p.corners[0]];
      const Point_2& c1 = coarse.uv[p.corners[1]];
      CHECK((1 - t) * Number(c0.x()) + t * Number(c1.x()) == Number(point.x()));
      CHECK((1 - t) * Number(c0.y()) + t * Number(c1.y()) == Number(point.y()));
    } else {
      ++in_faces;
      const auto w = ism::exact_face_weights(m, p, 0, point);
      CHECK(w[0] + w[1] + w[2] == 1);
      for (const Number& x : w) CHECK(x > 0);
      Number x = 0, y = 0;
      for (int k = 0; k < 3; ++k) {
        x += w[k] * Number(coarse.uv[p.corners[k]].x());
        y += w[k] * Number(coarse.uv[p.corners[k]].y());
      }
      CHECK(x == Number(point.x()));
      CHECK(y == Number(point.y()));
    }
  }
  CHECK(shared == 4);
  CHECK(on_edges == 10);
  CHECK(in_faces == 2);
}

TEST_CASE("locating by a walk finds the scan's place, also where the domain is not convex", "[algorithms][overlay]") {
  // A U: the n x n grid without the squares of its middle columns above the first row
  // (their inner vertices are left isolated). From vertex 0, the bottom-left corner, a
  // straight walk to the right arm's top crosses the gap and leaves the domain. Eighths
  // keep the grid and the edges' midpoints exact.
  const int n = 8;
  Triangulation u = grid(n);
  std::vector<bool> keep(u.mesh.number_of_faces(), true);
  for (int j = 1; j < n; ++j) {
    for (int i = 1; i < n - 1; ++i) keep[2 * (j * n + i)] = keep[2 * (j * n + i) + 1] = false;
  }
  Mesh mesh;
  for (ism::Vertex_index v : u.mesh.vertices()) mesh.add_vertex(u.mesh.point(v));
  for (ism::Face_index f : u.mesh.faces()) {
    if (!keep[f.idx()]) continue;
    const auto c = ism::face_corners(f, u.mesh);
    mesh.add_face(c[0], c[1], c[2]);
  }
  std::vector<Point_2> points;  // every vertex, edge midpoint and centroid of the U
  for (ism::Vertex_index v : mesh.vertices()) {
    if (!mesh.is_isolated(v)) points.push_back(u.uv[v.idx()]);
  }
  for (ism::Edge_index e : mesh.edges()) {
    const ism::Halfedge_index h = mesh.halfedge(e);
    points.push_back(CGAL::midpoint(u.uv[mesh.source(h).idx()], u.uv[mesh.target(h).idx()]));
  }
  for (ism::Face_index f : mesh.faces()) {
    const auto c = ism::face_corners(f, mesh);
    points.push_back(CGAL::centroid(u.uv[c[0].idx()], u.uv[c[1].idx()], u.uv[c[2].idx()]));
  }
  std::size_t kinds[3] = {0, 0, 0}, left_domain = 0;
  for (const Point_2& p : points) {
    const ism::MeshElement scanned = ism::locate_by_scan(mesh, u.uv, p);
    const ism::MeshElement walked = ism::locate_by_walk(mesh, u.uv, p);
    INFO("point " << p << " scanned " << int(scanned.kind) << ":" << scanned.index << " walked " << int(walked.kind) << ":" << walked.index);
    CHECK(walked == scanned);
    ++kinds[static_cast<int>(scanned.kind)];
    if (p.y() > 1.0 / n && p.x() > 1.0 - 1.0 / n) ++left_domain;  // beyond the gap from (0, 0)
  }
  CHECK(kinds[0] == mesh.number_of_vertices() - (n - 3) * (n - 1));  // less the isolated ones
  CHECK(kinds[1] == mesh.number_of_edges());
  CHECK(kinds[2] == mesh.number_of_faces());
  CHECK(left_domain > 0);
  CHECK_THROWS_AS(ism::locate_by_walk(mesh, u.uv, Point_2(0.5, 0.9)), ism::PreconditionError);  // in the gap
}

TEST_CASE("Tutte maps of shared disk meshes onto the square overlay like CGAL's arrangement",
          "[algorithms][overlay][shared]") {
  const auto square_map = [](const std::string& file) {
    Triangulation t{ism::read_mesh(ism::test::shared_mesh(file)), {}};
    ism::DiskMapOptions o;
    o.method = ism::DiskMethod::tutte;
    o.boundary.shape = ism::BoundaryShape::square;
    const ism::DiskMap map = ism::map_to_disk(t.mesh, o);
    REQUIRE(map.locally_injective);
    t.uv = map.uv;
    return t;
  };
  const Triangulation nefertiti = square_map("cgal/nefertiti.off");
  const Triangulation blob = square_map("cgal/blob.off");
  const Triangulation woody = square_map("common-3d-test-models/woody.obj");
  check_against_cgal(nefertiti, blob);
  CHECK(last_crossings > 500);
  check_against_cgal(woody, nefertiti);
  check_against_cgal(blob, blob);  // a mesh with itself: every node and edge shared
}

TEST_CASE("embeddings of different domains are refused", "[algorithms][overlay]") {
  Triangulation small = grid(2);
  for (Point_2& p : small.uv) p = Point_2(0.5 * p.x(), 0.5 * p.y());  // [0, 1/2]^2
  const Triangulation big = grid(2);
  CHECK_THROWS_AS(ism::overlay_planar({big.mesh, big.uv}, {small.mesh, small.uv}), ism::PreconditionError);
}

TEST_CASE("folded embeddings are refused, never crashed on", "[algorithms][overlay][degenerate]") {
  // The precondition (every face strictly counterclockwise) is the callers' to check;
  // broken, the overlay reports it (the walks, or the pieces and crossings that no
  // longer fit together) instead of reading or writing out of bounds. An inner vertex
  // of a 4-grid is pushed across its neighbours, folding its faces over theirs.
  const Triangulation b = grid(5, true);
  for (const Point_2& moved : {Point_2(0.55, 0.45), Point_2(0.9, 0.1), Point_2(0.3, 0.7), Point_2(0.61, 0.2)}) {
    Triangulation a = grid(4);
    a.uv[1 * 5 + 1] = moved;  // vertex (1, 1) of the 4-grid, at (0.25, 0.25) when valid
    INFO("moved to " << moved);
    CHECK_THROWS_AS(ism::overlay_planar({a.mesh, a.uv}, {b.mesh, b.uv}), ism::PreconditionError);
    CHECK_THROWS_AS(ism::overlay_planar({b.mesh, b.uv}, {a.mesh, a.uv}), ism::PreconditionError);
  }
}

TEST_CASE("randomly folded embeddings give a PreconditionError or a tessellation, nothing else", "[algorithms][overlay][degenerate]") {
  // Inner vertices of a grid moved onto other vertices, onto lattice points of the other
  // mesh, or anywhere, over grids and Delaunay meshes: every kind of broken
  // precondition the tracers and the pieces' guards meet. (Built with sanitizers, this
  // also shows they read and write nothing out of bounds.)
  std::mt19937 random(777);
  std::size_t refused = 0, returned = 0;
  for (int t = 0; t < 400; ++t) {
    const int n = 3 + t % 6;
    Triangulation a = grid(n, t % 2 == 1);
    const Triangulation b = t % 3 == 0 ? delaunay(random_square_points(t, 10 + t % 40, 2)) : grid(2 + (t / 5) % 7, (t / 3) % 2 == 1);
    std::vector<std::size_t> inner;
    for (std::size_t v = 0; v < a.uv.size(); ++v) {
      const Point_2& p = a.uv[v];
      if (p.x() > 0 && p.x() < 1 && p.y() > 0 && p.y() < 1) inner.push_back(v);
    }
    for (int k = 0; k < 1 + t % 3; ++k) {
      const std::size_t v = inner[random() % inner.size()];
      switch (random() % 4) {
        case 0: a.uv[v] = a.uv[inner[random() % inner.size()]]; break;
        case 1: a.uv[v] = Point_2(double(1 + random() % 7) / 8, double(1 + random() % 7) / 8); break;
        case 2: a.uv[v] = Point_2(double(1 + random() % 9) / 10, double(1 + random() % 9) / 10); break;
        default: {
          std::uniform_real_distribution<double> unit(0.01, 0.99);
          const double x = unit(random);
          a.uv[v] = Point_2(x, unit(random));
        }
      }
    }
    for (const bool a_first : {true, false}) {
      INFO("case " << t << (a_first ? ", folded mesh as A" : ", folded mesh as B"));
      try {
        a_first ? ism::overlay_planar({a.mesh, a.uv}, {b.mesh, b.uv}) : ism::overlay_planar({b.mesh, b.uv}, {a.mesh, a.uv});
        ++returned;  // a move that left every face counterclockwise, or a fold no guard met
      } catch (const ism::PreconditionError&) {
        ++refused;
      }
    }
  }
  INFO(refused << " refused, " << returned << " returned");
  CHECK(refused > 400);
}

TEST_CASE("the interpolation mesh keeps both meshes' vertices and tiles the domain", "[algorithms][overlay]") {
  const Triangulation a = delaunay(random_square_points(7, 60, 2));
  const Triangulation b = delaunay(random_square_points(8, 45, 3));
  const ism::MutualTessellation m = ism::overlay_planar({a.mesh, a.uv}, {b.mesh, b.uv});
  const ism::InterpolationMesh merged = ism::interpolation_mesh(m, a.mesh, b.mesh);
  REQUIRE(merged.on_a.size() == merged.on_b.size());
  // Every vertex of A sits at its own point in geometry 0; likewise for B.
  for (ism::Vertex_index v : a.mesh.vertices()) CHECK(merged.on_a[m.node_of_a_vertex[v.idx()]] == a.mesh.point(v));
  for (ism::Vertex_index v : b.mesh.vertices()) CHECK(merged.on_b[m.node_of_b_vertex[v.idx()]] == b.mesh.point(v));
  // The triangles are positive in the domain and their areas add up to the square's.
  Number total = 0;
  for (const ism::Triangle& t : merged.triangles) {
    std::array<std::pair<Number, Number>, 3> p;
    for (int k = 0; k < 3; ++k) {
      if (t[k] < m.nodes.size()) {
        p[k] = ism::exact_position(m, m.nodes[t[k]]);
      } else {
        // A cell centroid: its position on A (a flat mesh here) is the domain point.
        p[k] = {Number(merged.on_a[t[k]].x()), Number(merged.on_a[t[k]].y())};
      }
    }
    const Number twice = (p[1].first - p[0].first) * (p[2].second - p[0].second) -
                         (p[1].second - p[0].second) * (p[2].first - p[0].first);
    CHECK(twice > 0);
    total += twice / 2;
  }
  if (merged.centroids == 0) CHECK(total == 1);
}

TEST_CASE("boundaries that cannot be merged are refused with the reason", "[algorithms][overlay]") {
  // The grid over [0,1]^2 twice, around the centre (0.5, 0.5). B's boundary midpoint
  // (1, 0.5) moved inwards along its direction to (0.9, 0.5): A has a vertex there.
  const Mesh mesh = ism::test::grid(2);
  std::vector<Point_2> uv;
  for (ism::Vertex_index v : mesh.vertices()) uv.emplace_back(mesh.point(v).x(), mesh.point(v).y());
  std::vector<Point_2> moved = uv;
  moved[5] = Point_2(0.9, 0.5);  // vertex (i, j) = (2, 1)
  CHECK_THROWS_WITH(ism::merge_boundaries({mesh, uv}, {mesh, moved}),
                    Catch::Contains("in the direction of boundary vertex 5 but not at it"));
  // B's boundary bent past the centre: not star-shaped, refused for B too.
  std::vector<Point_2> bent = uv;
  bent[5] = Point_2(0.2, 0.5);
  CHECK_THROWS_WITH(ism::merge_boundaries({mesh, uv}, {mesh, bent}), Catch::Contains("the boundary of B is not star-shaped"));
}

TEST_CASE("circle maps overlay once their boundaries are merged", "[algorithms][overlay][shared]") {
  const auto circle_map = [](const std::string& file) {
    Triangulation t{ism::read_mesh(ism::test::shared_mesh(file)), {}};
    ism::DiskMapOptions o;
    o.method = ism::DiskMethod::tutte;
    const ism::DiskMap map = ism::map_to_disk(t.mesh, o);
    REQUIRE(map.locally_injective);
    t.uv = map.uv;
    return t;
  };
  for (const auto& [fa, fb] : {std::make_pair("cgal/nefertiti.off", "cgal/blob.off"),
                               std::make_pair("common-3d-test-models/woody.obj", "cgal/nefertiti.off")}) {
    INFO(fa << " + " << fb);
    const Triangulation a = circle_map(fa), b = circle_map(fb);
    // Different inscribed polygons: not one domain as they are.
    CHECK_THROWS_AS(ism::overlay_planar({a.mesh, a.uv}, {b.mesh, b.uv}), ism::PreconditionError);
    const ism::BoundaryMergedPair merged = ism::merge_boundaries({a.mesh, a.uv}, {b.mesh, b.uv});
    const std::vector<ism::Vertex_index> loop_a = ism::boundary_loops(a.mesh).at(0), loop_b = ism::boundary_loops(b.mesh).at(0);
    std::set<Point_2> on_a;
    for (ism::Vertex_index v : loop_a) on_a.insert(a.uv[v.idx()]);
    std::size_t shared = 0;  // both circle maps put a vertex at angle 0
    for (ism::Vertex_index v : loop_b) shared += on_a.count(b.uv[v.idx()]);
    CHECK(shared == 1);
    CHECK(merged.inserted_into_a == loop_b.size() - shared);
    CHECK(merged.inserted_into_b == loop_a.size() - shared);
    CHECK(ism::boundary_loops(merged.mesh_a).at(0).size() == loop_a.size() + loop_b.size() - shared);
    CHECK(ism::boundary_loops(merged.mesh_b).at(0).size() == loop_a.size() + loop_b.size() - shared);
    const ism::MutualTessellation m = ism::overlay_planar({merged.mesh_a, merged.uv_a}, {merged.mesh_b, merged.uv_b});
    CHECK(static_cast<long long>(m.nodes.size()) - static_cast<long long>(m.edges) + static_cast<long long>(m.cells.size()) == 1);
    // The cells are positive and tile the merged polygon exactly.
    Number cells = 0;
    for (const ism::TessellationCell& cell : m.cells) {
      const Number twice = twice_area(m, cell);
      CHECK(twice > 0);
      cells += twice;
    }
    Number polygon = 0;
    const std::vector<ism::Vertex_index> loop = ism::boundary_loops(merged.mesh_a).at(0);
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const Point_2& p = merged.uv_a[loop[k].idx()];
      const Point_2& q = merged.uv_a[loop[(k + 1) % loop.size()].idx()];
      polygon += Number(p.x()) * q.y() - Number(p.y()) * q.x();
    }
    CHECK(cells == polygon);
  }
}
