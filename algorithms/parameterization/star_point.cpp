#include "algorithms/parameterization/star_point.h"

#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include "kernel/predicates.h"
#include "kernel/surface_point.h"

namespace ism {
namespace {

using ET = CGAL::Gmpzf;

std::array<Point_3, 3> corners_of(const Mesh& mesh, Face_index f) {
  const auto c = face_corners(f, mesh);
  return {mesh.point(c[0]), mesh.point(c[1]), mesh.point(c[2])};
}

}  // namespace

int volume_sign(const Mesh& mesh) {
  // Six times the signed volume: sum over faces of det[a, b, c], exactly.
  Exact_rational six_volume = 0;
  for (Face_index f : mesh.faces()) {
    const auto p = corners_of(mesh, f);
    const Exact_rational ax(p[0].x()), ay(p[0].y()), az(p[0].z());
    const Exact_rational bx(p[1].x()), by(p[1].y()), bz(p[1].z());
    const Exact_rational cx(p[2].x()), cy(p[2].y()), cz(p[2].z());
    six_volume += ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
  }
  return six_volume > 0 ? 1 : (six_volume < 0 ? -1 : 0);
}

bool is_star_point(const Mesh& mesh, const Point_3& p) {
  const int outward = volume_sign(mesh);
  if (outward == 0) return false;
  const Orientation inner = outward > 0 ? Orientation::negative : Orientation::positive;
  for (Face_index f : mesh.faces()) {
    const auto c = corners_of(mesh, f);
    if (orientation_3(c[0], c[1], c[2], p) != inner) return false;
  }
  return true;
}

StarPointResult find_star_point(const Mesh& mesh) {
  StarPointResult result;
  const int outward = volume_sign(mesh);
  if (outward == 0) return result;

  // Variables 0..2: the point p; variable 3: the slack t. Free except t <= 1.
  CGAL::Quadratic_program<ET> lp(CGAL::SMALLER, false, 0, false, 0);
  lp.set_u(3, true, 1);
  lp.set_c(3, -1);  // minimize -t
  int row = 0;
  for (Face_index f : mesh.faces()) {
    const auto c = corners_of(mesh, f);
    const ET ax(c[0].x()), ay(c[0].y()), az(c[0].z());
    const ET ux = ET(c[1].x()) - ax, uy = ET(c[1].y()) - ay, uz = ET(c[1].z()) - az;
    const ET vx = ET(c[2].x()) - ax, vy = ET(c[2].y()) - ay, vz = ET(c[2].z()) - az;
    // Outward normal (flipped for inward-facing meshes).
    ET nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    if (outward < 0) {
      nx = -nx;
      ny = -ny;
      nz = -nz;
    }
    lp.set_a(0, row, nx);
    lp.set_a(1, row, ny);
    lp.set_a(2, row, nz);
    lp.set_a(3, row, 1);
    lp.set_b(row, nx * ax + ny * ay + nz * az);
    ++row;
  }
  const CGAL::Quadratic_program_solution<ET> solution = CGAL::solve_linear_program(lp, ET());
  if (!solution.is_optimal()) return result;
  const auto t = -solution.objective_value();  // the largest slack
  if (!(t > 0)) return result;
  result.star_shaped = true;
  auto value = solution.variable_values_begin();
  const double x = CGAL::to_double(*value++);
  const double y = CGAL::to_double(*value++);
  const double z = CGAL::to_double(*value++);
  const Point_3 candidate(x, y, z);
  if (is_star_point(mesh, candidate)) result.point = candidate;
  return result;
}

}  // namespace ism
