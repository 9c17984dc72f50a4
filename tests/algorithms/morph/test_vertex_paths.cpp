// Vertex paths (algorithms/morph/vertex_paths.h) on a real closed mesh whose B is A
// turned by 120 degrees and moved: every path ends exactly on both shapes; the linear
// path shrinks the middle frames while the polar and ARAP paths keep them rigid (every
// edge its length, the volume its value), as Alexa's survey says they should.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>

#include "algorithms/morph/frame_measures.h"
#include "algorithms/morph/laplacian_path.h"
#include "kernel/error.h"
#include "algorithms/morph/polar_decomposition.h"
#include "algorithms/morph/vertex_paths.h"
#include "kernel/mesh.h"
#include "tests/test_paths.h"

namespace ism {
namespace {

MorphMesh turned_copy(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& shift) {
  const Mesh mesh = read_mesh(test::shared_mesh("cgal/sphere.off"));
  MorphMesh morph;
  morph.on_a = mesh_points(mesh);
  morph.triangles = mesh_triangles(mesh);
  for (const Point_3& p : morph.on_a) {
    const Eigen::Vector3d q = rotation * Eigen::Vector3d(p.x(), p.y(), p.z()) + shift;
    morph.on_b.emplace_back(q.x(), q.y(), q.z());
  }
  return morph;
}

double edge_length(const std::vector<Point_3>& p, Index u, Index v) { return std::sqrt(CGAL::squared_distance(p[u], p[v])); }

// The largest relative change of an edge's length between A and the frame.
double worst_edge_change(const MorphMesh& morph, const std::vector<Point_3>& frame) {
  double worst = 0;
  for (const Triangle& t : morph.triangles)
    for (int k = 0; k < 3; ++k) {
      const double a = edge_length(morph.on_a, t[k], t[(k + 1) % 3]), f = edge_length(frame, t[k], t[(k + 1) % 3]);
      worst = std::max(worst, std::abs(f - a) / a);
    }
  return worst;
}

}  // namespace

TEST_CASE("polar decomposition: a rotation times a symmetric stretch, interpolated from I to M", "[morph][paths]") {
  Eigen::Matrix3d m;
  m << 2.0, 0.3, -0.1, -0.4, 1.1, 0.2, 0.05, 0.6, 0.7;
  const PolarDecomposition p = polar_decomposition(m);
  CHECK((p.rotation * p.rotation.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-12);
  CHECK(p.rotation.determinant() == Approx(1.0).margin(1e-12));
  CHECK((p.stretch - p.stretch.transpose()).norm() < 1e-12);
  CHECK((p.rotation * p.stretch - m).norm() < 1e-12);
  CHECK(interpolated_transform(p, 0.0) == Eigen::Matrix3d::Identity());
  CHECK((interpolated_transform(p, 1.0) - m).norm() < 1e-12);
  // A reflection keeps a proper rotation; the stretch takes the sign.
  const Eigen::Matrix3d mirror = Eigen::Vector3d(1, 1, -1).asDiagonal();
  const PolarDecomposition r = polar_decomposition(mirror * m);
  CHECK(r.rotation.determinant() == Approx(1.0).margin(1e-12));
  CHECK((r.rotation * r.stretch - mirror * m).norm() < 1e-12);
}

TEST_CASE("vertex paths on a turned sphere: exact ends, rigid middles for polar and arap", "[morph][paths]") {
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(2.0 * M_PI / 3.0, Eigen::Vector3d(1, 2, 0.5).normalized()).toRotationMatrix();
  const MorphMesh morph = turned_copy(rotation, {0.3, -2.0, 1.0});
  const double volume_a = measure_frame(morph.on_a, morph.triangles, false).volume;
  REQUIRE(measure_frame(morph.on_a, morph.triangles, false).closed);
  for (const VertexPathKind kind : {VertexPathKind::linear, VertexPathKind::polar, VertexPathKind::arap}) {
    INFO(to_string(kind));
    const auto paths = make_vertex_paths(morph, kind);
    CHECK(paths->frame(0.0) == morph.on_a);
    CHECK(paths->frame(1.0) == morph.on_b);
    CHECK_THROWS(paths->frame(1.5));
    const std::vector<Point_3> middle = paths->frame(0.5);
    const FrameMeasures m = measure_frame(middle, morph.triangles, true);
    if (kind == VertexPathKind::linear) {
      // A 120-degree turn taken linearly halves the shape across the turn: a quarter
      // of its volume is left half-way.
      CHECK(m.volume < 0.3 * volume_a);
      CHECK(worst_edge_change(morph, middle) > 0.4);
    } else {
      CHECK(m.volume == Approx(volume_a).epsilon(1e-6));
      CHECK(worst_edge_change(morph, middle) < 1e-6);
      CHECK(m.self_intersections == 0);
    }
  }
}

TEST_CASE("arap paths: a bent copy bends each part rigidly, polar cannot", "[morph][paths]") {
  // B: the upper half of the sphere turned 90 degrees about the x axis through the
  // origin, the lower half kept; a non-rigid map that one global transform cannot fit.
  const Mesh mesh = read_mesh(test::shared_mesh("cgal/sphere.off"));
  MorphMesh morph;
  morph.on_a = mesh_points(mesh);
  morph.triangles = mesh_triangles(mesh);
  for (const Point_3& p : morph.on_a) {
    const double s = std::clamp(p.z() * 4.0 + 0.5, 0.0, 1.0);  // 0 below, 1 above, a band between
    const Eigen::Matrix3d r = Eigen::AngleAxisd(s * M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const Eigen::Vector3d q = r * Eigen::Vector3d(p.x(), p.y(), p.z());
    morph.on_b.emplace_back(q.x(), q.y(), q.z());
  }
  const auto arap = make_vertex_paths(morph, VertexPathKind::arap);
  const auto linear = make_vertex_paths(morph, VertexPathKind::linear);
  // The half that only turns keeps its edges far better on the ARAP path.
  const auto top_change = [&](const std::vector<Point_3>& frame) {
    double worst = 0;
    for (const Triangle& t : morph.triangles) {
      if (!(morph.on_a[t[0]].z() > 0.3 && morph.on_a[t[1]].z() > 0.3 && morph.on_a[t[2]].z() > 0.3)) continue;
      for (int k = 0; k < 3; ++k) {
        const double a = edge_length(morph.on_a, t[k], t[(k + 1) % 3]), f = edge_length(frame, t[k], t[(k + 1) % 3]);
        worst = std::max(worst, std::abs(f - a) / a);
      }
    }
    return worst;
  };
  const double arap_change = top_change(arap->frame(0.5)), linear_change = top_change(linear->frame(0.5));
  INFO("arap " << arap_change << ", linear " << linear_change);
  CHECK(arap_change < 0.5 * linear_change);
}

TEST_CASE("arap paths: a bar bent by 90 degrees keeps its area half-way, the linear path shrinks it", "[morph][paths]") {
  // A: an open tube of radius 0.2 along x from 0 to 4. B: the same tube with its middle
  // unit of length bent through 90 degrees round a circle (centre line radius 2 / pi),
  // the last 1.5 units then running along y. The bent part of a tube round a circle has
  // exactly the straight part's area (inner and outer sides compensate), so A and B have
  // the same area up to the triangulation.
  const int around = 24, along = 160;
  const double r = 0.2, length = 4.0, pi = M_PI, radius = 2.0 / pi;
  MorphMesh morph;
  for (int i = 0; i <= along; ++i) {
    const double x = length * i / along;
    for (int j = 0; j < around; ++j) {
      const double a = 2 * pi * j / around, dy = r * std::cos(a), dz = r * std::sin(a);
      morph.on_a.emplace_back(x, dy, dz);
      if (x <= 1.5) {
        morph.on_b.emplace_back(x, dy, dz);
      } else if (x <= 2.5) {
        const double angle = (x - 1.5) / radius;  // the centre line turns about (1.5, radius)
        const double rho = radius - dy;
        morph.on_b.emplace_back(1.5 + rho * std::sin(angle), radius - rho * std::cos(angle), dz);
      } else {
        morph.on_b.emplace_back(1.5 + radius - dy, radius + (x - 2.5), dz);
      }
    }
  }
  for (int i = 0; i < along; ++i) {
    for (int j = 0; j < around; ++j) {
      const Index a = i * around + j, b = i * around + (j + 1) % around, c = a + around, d = b + around;
      morph.triangles.push_back({a, c, d});
      morph.triangles.push_back({a, d, b});
    }
  }
  const double area_a = measure_frame(morph.on_a, morph.triangles, false).area;
  const double area_b = measure_frame(morph.on_b, morph.triangles, false).area;
  REQUIRE(area_b == Approx(area_a).epsilon(0.01));
  const auto loss = [&](VertexPathKind kind) {
    const auto paths = make_vertex_paths(morph, kind);
    REQUIRE(paths->frame(0.0) == morph.on_a);
    REQUIRE(paths->frame(1.0) == morph.on_b);
    return 1 - measure_frame(paths->frame(0.5), morph.triangles, false).area / area_a;
  };
  const double arap = loss(VertexPathKind::arap), linear = loss(VertexPathKind::linear);
  INFO("area lost half-way: arap " << arap << ", linear " << linear);
  CHECK(std::abs(arap) < 0.03);
  CHECK(linear > 0.05);
  CHECK(linear > 3 * std::abs(arap));
}

TEST_CASE("frame measures: area, volume, closedness and self-intersections of known shapes", "[morph][paths]") {
  // A unit right tetrahedron, outward.
  const std::vector<Point_3> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const std::vector<Triangle> tet{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  const FrameMeasures m = measure_frame(p, tet, true);
  CHECK(m.closed);
  CHECK(m.volume == Approx(1.0 / 6.0).epsilon(1e-14));
  CHECK(m.area == Approx(1.5 + std::sqrt(3.0) / 2.0).epsilon(1e-14));
  CHECK(m.self_intersections == 0);
  // Push the apex through the opposite face: the tetrahedron turns inside out through
  // itself, and its side faces cross the moved face.
  std::vector<Point_3> folded = p;
  folded[3] = Point_3(0.2, 0.2, -0.5);
  const FrameMeasures f = measure_frame(folded, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}, true);
  CHECK(f.volume < 0);
  // An open strip is not closed; a degenerate triangle is counted apart.
  const FrameMeasures open = measure_frame({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}}, {{0, 1, 3}, {1, 2, 3}}, true);
  CHECK_FALSE(open.closed);
  const FrameMeasures flat = measure_frame({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}}, {{0, 1, 3}, {0, 2, 1}}, true);
  CHECK(flat.degenerate_triangles == 1);
}

}  // namespace ism

namespace ism {

TEST_CASE("laplacian paths: one schedule for all is the linear path; staggered schedules change parts in turn",
          "[morph][paths]") {
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const MorphMesh turned = turned_copy(rotation, {0.5, 0.0, 0.0});
  const auto uniform = make_vertex_paths(turned, VertexPathKind::laplacian);
  const std::vector<Point_3> linear = morph_frame(turned, 0.3), mine = uniform->frame(0.3);
  for (std::size_t v = 0; v < linear.size(); ++v) CHECK(std::sqrt(CGAL::squared_distance(linear[v], mine[v])) < 1e-9);
  // B: both ends of the sphere (|x| > 0.2 r) swell to 1.6 times their size, smoothly.
  MorphMesh morph = turned_copy(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  const std::size_t n = morph.on_a.size();
  double r = 0;
  for (const Point_3& p : morph.on_a) r = std::max(r, std::abs(p.x()));
  for (std::size_t v = 0; v < n; ++v) {
    const Point_3& p = morph.on_a[v];
    const double w = std::clamp((std::abs(p.x()) - 0.2 * r) / (0.4 * r), 0.0, 1.0);
    const double scale = 1.0 + 0.6 * w;
    morph.on_b[v] = Point_3(scale * p.x(), scale * p.y(), scale * p.z());
  }
  // The side x < -0.2 r changes during [0, 0.5], the side x > 0.2 r during [0.5, 1], the
  // band between over the whole morph: at t = 0.5 the first side is (nearly) B, the other A.
  TransitionTimes times;
  for (const Point_3& p : morph.on_a) {
    times.start.push_back(p.x() < -0.2 * r ? 0.0 : p.x() > 0.2 * r ? 0.5 : 0.0);
    times.end.push_back(p.x() < -0.2 * r ? 0.5 : p.x() > 0.2 * r ? 1.0 : 1.0);
  }
  const auto staggered = make_laplacian_paths(morph, times);
  CHECK(staggered->frame(0.0) == morph.on_a);
  CHECK(staggered->frame(1.0) == morph.on_b);
  // Laplacian coordinates fix a shape up to translation, so compare edge vectors: deep
  // on the left they are B's, deep on the right A's (the linear path has neither).
  const auto edge_error = [&](const std::vector<Point_3>& frame, bool left_side) {
    const std::vector<Point_3>& want = left_side ? morph.on_b : morph.on_a;
    double error = 0, length = 0;
    for (const Triangle& t : morph.triangles) {
      bool inside = true;
      for (Index v : t) inside = inside && (left_side ? morph.on_a[v].x() < -0.6 * r : morph.on_a[v].x() > 0.6 * r);
      if (!inside) continue;
      for (int k = 0; k < 3; ++k) {
        const Vector_3 e = frame[t[(k + 1) % 3]] - frame[t[k]], w = want[t[(k + 1) % 3]] - want[t[k]];
        error += std::sqrt((e - w).squared_length());
        length += std::sqrt(w.squared_length());
      }
    }
    REQUIRE(length > 0);
    return error / length;
  };
  const std::vector<Point_3> half = staggered->frame(0.5), straight = morph_frame(morph, 0.5);
  INFO("edge error left " << edge_error(half, true) << " right " << edge_error(half, false) << "; linear "
                          << edge_error(straight, true) << " / " << edge_error(straight, false));
  CHECK(edge_error(half, true) < 0.2 * edge_error(straight, true));
  CHECK(edge_error(half, false) < 0.2 * edge_error(straight, false));
  // Bad schedules are refused.
  TransitionTimes reversed = times;
  std::swap(reversed.start[0], reversed.end[0]);
  reversed.start[0] = 0.9, reversed.end[0] = 0.1;
  CHECK_THROWS_AS(make_laplacian_paths(morph, reversed), PreconditionError);
  CHECK_THROWS_AS(make_laplacian_paths(morph, uniform_times(n - 1)), PreconditionError);
}

}  // namespace ism

namespace ism {

TEST_CASE("schedules grown from seed vertices start at the seeds and end at the farthest vertex", "[morph][paths]") {
  const Mesh mesh = read_mesh(test::shared_mesh("cgal/sphere.off"));
  MapMesh a;
  a.points = mesh_points(mesh);
  a.triangles = mesh_triangles(mesh);
  const auto [start, end] = schedule_grown_from(a, {0}, 0.25);
  REQUIRE(start.size() == a.points.size());
  CHECK(start[0] == 0.0);
  CHECK(end[0] == 0.25);
  double latest = 0;
  for (std::size_t v = 0; v < start.size(); ++v) {
    CHECK(start[v] >= 0.0);
    CHECK(end[v] == Approx(start[v] + 0.25).margin(1e-15));
    latest = std::max(latest, start[v]);
  }
  CHECK(latest == Approx(0.75).margin(1e-15));
  // A neighbour of the seed starts before the vertex farthest from it.
  const Vertex_index neighbour = mesh.target(mesh.halfedge(Vertex_index(0)));
  CHECK(start[neighbour.idx()] < 0.2);
  CHECK_THROWS_AS(schedule_grown_from(a, {0}, 0.0), PreconditionError);
  CHECK_THROWS_AS(schedule_grown_from(a, {static_cast<Index>(a.points.size())}, 0.5), PreconditionError);
  CHECK_THROWS_AS(schedule_grown_from(a, {}, 0.5), PreconditionError);
}

}  // namespace ism
