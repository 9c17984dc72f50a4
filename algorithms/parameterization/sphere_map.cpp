#include "algorithms/parameterization/sphere_map.h"

#include <algorithm>
#include <cmath>

#include "algorithms/parameterization/disk_map.h"
#include "algorithms/parameterization/simplification_embedding.h"
#include "algorithms/parameterization/star_point.h"
#include "kernel/error.h"
#include "kernel/predicates.h"
#include "kernel/surface_point.h"
#include "kernel/topology.h"

namespace ism {
namespace {

// Radius of the regular polygon in the plane z = 1 that the removed star's link is
// laid on: the link then sits about 76 degrees from the north pole.
constexpr double lift_polygon_radius = 4.0;

Point_3 normalized(double x, double y, double z) {
  const double n = std::sqrt(x * x + y * y + z * z);
  return {x / n, y / n, z / n};
}

std::vector<Point_3> central_projection(const Mesh& mesh, const Point_3& centre) {
  std::vector<Point_3> xyz(mesh.number_of_vertices());
  for (Vertex_index v : mesh.vertices()) {
    const Point_3& p = mesh.point(v);
    xyz[v.idx()] = normalized(p.x() - centre.x(), p.y() - centre.y(), p.z() - centre.z());
  }
  return xyz;
}

Point_3 vertex_centroid(const Mesh& mesh) {
  double x = 0, y = 0, z = 0;
  for (Vertex_index v : mesh.vertices()) {
    x += mesh.point(v).x();
    y += mesh.point(v).y();
    z += mesh.point(v).z();
  }
  const double n = static_cast<double>(mesh.number_of_vertices());
  return {x / n, y / n, z / n};
}

void mirror(std::vector<Point_3>& xyz) {
  for (Point_3& p : xyz) p = Point_3(-p.x(), p.y(), p.z());
}

// Alexa's relaxation with Gumhold's recentering, from `xyz`.
bool relax(const Mesh& mesh, std::vector<Point_3>& xyz, const SphereMapOptions& options, int orientation_sign,
           int& rounds) {
  std::vector<Point_3> next(xyz.size());
  for (rounds = 0; rounds < options.max_relaxation_rounds;) {
    for (int k = 0; k < options.check_every; ++k, ++rounds) {
      for (Vertex_index v : mesh.vertices()) {
        double x = 0, y = 0, z = 0;
        for (Vertex_index u : CGAL::vertices_around_target(mesh.halfedge(v), mesh)) {
          x += xyz[u.idx()].x();
          y += xyz[u.idx()].y();
          z += xyz[u.idx()].z();
        }
        next[v.idx()] = normalized(x, y, z);
      }
      double cx = 0, cy = 0, cz = 0;
      for (const Point_3& p : next) {
        cx += p.x();
        cy += p.y();
        cz += p.z();
      }
      const double n = static_cast<double>(next.size());
      for (std::size_t i = 0; i < next.size(); ++i) {
        xyz[i] = normalized(next[i].x() - cx / n, next[i].y() - cy / n, next[i].z() - cz / n);
      }
    }
    std::vector<Point_3> oriented = xyz;
    if (orientation_sign < 0) mirror(oriented);
    if (non_positive_sphere_faces(mesh, oriented).empty()) return true;
  }
  return false;
}

// The Tutte map of the mesh minus the star of its highest-valence vertex, lifted.
std::vector<Point_3> tutte_lift(const Mesh& mesh, std::vector<std::string>& log) {
  Vertex_index pole = *mesh.vertices().begin();
  for (Vertex_index v : mesh.vertices()) {
    if (mesh.degree(v) > mesh.degree(pole)) pole = v;
  }
  // The disk: every face not incident to the pole, with vertices renumbered.
  Mesh disk;
  std::vector<Vertex_index> to_disk(mesh.number_of_vertices());
  std::vector<Vertex_index> from_disk;
  for (Vertex_index v : mesh.vertices()) {
    if (v == pole) continue;
    to_disk[v.idx()] = disk.add_vertex(mesh.point(v));
    from_disk.push_back(v);
  }
  for (Face_index f : mesh.faces()) {
    const auto c = face_corners(f, mesh);
    if (c[0] == pole || c[1] == pole || c[2] == pole) continue;
    disk.add_face(to_disk[c[0].idx()], to_disk[c[1].idx()], to_disk[c[2].idx()]);
  }
  DiskMapOptions options;
  options.method = DiskMethod::tutte;
  options.boundary.shape = BoundaryShape::regular_polygon;
  // The link, counterclockwise as the disk's boundary, every vertex a corner.
  const std::vector<Halfedge_index> around = outgoing_halfedges_ccw(mesh, pole);
  for (auto it = around.rbegin(); it != around.rend(); ++it) {
    options.boundary.corners.push_back(to_disk[mesh.target(*it).idx()]);
  }
  DiskMap planar = map_to_disk(disk, options);
  for (const std::string& line : planar.fallbacks) log.push_back("tutte_lift: " + line);
  std::vector<Point_3> xyz(mesh.number_of_vertices());
  for (Vertex_index d : disk.vertices()) {
    const Point_2& p = planar.uv[d.idx()];
    xyz[from_disk[d.idx()].idx()] =
        normalized(lift_polygon_radius * p.x(), lift_polygon_radius * p.y(), 1.0);
  }
  xyz[pole.idx()] = Point_3(0, 0, -1);
  return xyz;
}

}  // namespace

const char* to_string(SphereMethod method) {
  switch (method) {
    case SphereMethod::automatic: return "auto";
    case SphereMethod::central: return "central";
    case SphereMethod::relaxation: return "relaxation";
    case SphereMethod::simplification: return "simplify";
    case SphereMethod::tutte_lift: return "tutte-lift";
  }
  return "?";
}

SphereMethod sphere_method_from_string(const std::string& name) {
  for (SphereMethod m : {SphereMethod::automatic, SphereMethod::central, SphereMethod::relaxation,
                         SphereMethod::simplification, SphereMethod::tutte_lift}) {
    if (name == to_string(m)) return m;
  }
  throw PreconditionError("unknown sphere method '" + name + "' (auto, central, relaxation, simplify, tutte-lift)");
}

std::vector<Face_index> non_positive_sphere_faces(const Mesh& mesh, const std::vector<Point_3>& xyz) {
  std::vector<Face_index> bad;
  for (Face_index f : mesh.faces()) {
    const auto c = face_corners(f, mesh);
    if (orientation_3_origin(xyz[c[0].idx()], xyz[c[1].idx()], xyz[c[2].idx()]) != Orientation::positive) {
      bad.push_back(f);
    }
  }
  return bad;
}

SphereMap map_to_sphere(const Mesh& mesh, const SphereMapOptions& options) {
  const long long chi = euler_characteristic(mesh);
  for (Halfedge_index h : mesh.halfedges()) {
    if (mesh.is_border(h)) throw PreconditionError("a sphere map needs a closed mesh (this one has a boundary)");
  }
  if (chi != 2) throw PreconditionError("a sphere map needs genus 0 (Euler characteristic 2, found " + std::to_string(chi) + ")");

  SphereMap result;
  const int sign = volume_sign(mesh);
  // Central projection and relaxation inherit the geometry's orientation, so an
  // inward-facing mesh is mirrored; simplification and the Tutte lift are oriented by
  // the combinatorics.
  const auto finish = [&](std::vector<Point_3> xyz, SphereMethod method) {
    const bool combinatorial = method == SphereMethod::simplification || method == SphereMethod::tutte_lift;
    if (sign < 0 && !combinatorial) mirror(xyz);
    result.xyz = std::move(xyz);
    result.method_used = method;
    result.non_positive_faces = non_positive_sphere_faces(mesh, result.xyz).size();
    result.locally_injective = result.non_positive_faces == 0;
    return result.locally_injective;
  };
  const bool fallback = options.allow_fallback && options.method == SphereMethod::automatic;
  const SphereMethod first = options.method == SphereMethod::automatic ? SphereMethod::central : options.method;

  if (first == SphereMethod::central) {
    const StarPointResult star = find_star_point(mesh);
    result.star_shaped = star.star_shaped;
    if (star.point) {
      if (finish(central_projection(mesh, *star.point), SphereMethod::central)) return result;
      result.fallbacks.push_back("central: " + std::to_string(result.non_positive_faces) +
                                 " faces not positive after rounding the projection");
    } else {
      result.fallbacks.push_back(star.star_shaped ? "central: the kernel is too thin for a double star point"
                                                  : "central: the mesh is not star-shaped");
    }
    if (!fallback) {
      if (result.xyz.empty()) finish(central_projection(mesh, vertex_centroid(mesh)), SphereMethod::central);
      return result;
    }
  }
  if (first == SphereMethod::relaxation || (fallback && first == SphereMethod::central)) {
    std::vector<Point_3> xyz = central_projection(mesh, vertex_centroid(mesh));
    int rounds = 0;
    const bool ok = relax(mesh, xyz, options, sign, rounds);
    if (finish(xyz, SphereMethod::relaxation)) return result;
    result.fallbacks.push_back("relaxation: " + std::to_string(result.non_positive_faces) +
                               " faces not positive after " + std::to_string(rounds) + " rounds" +
                               (ok ? "" : " (round limit)"));
    if (!fallback && first == SphereMethod::relaxation) return result;
  }
  if (first == SphereMethod::simplification || (fallback && first == SphereMethod::central)) {
    // The base is placed combinatorially (its own vertices' positions may be flat or
    // inverted after simplification): a tetrahedron as the regular one, mirrored if
    // its faces come out negative; anything larger by the Tutte lift.
    const auto embed_base = [](const Mesh& base) {
      if (base.number_of_vertices() == 4) {
        const double s = 1 / std::sqrt(3.0);
        std::vector<Point_3> xyz{Point_3(s, s, s), Point_3(s, -s, -s), Point_3(-s, s, -s), Point_3(-s, -s, s)};
        if (!non_positive_sphere_faces(base, xyz).empty()) mirror(xyz);
        return xyz;
      }
      std::vector<std::string> base_log;
      return tutte_lift(base, base_log);
    };
    const SimplificationEmbedding simplified = simplification_embedding(mesh, embed_base);
    if (!simplified.xyz.empty() && finish(simplified.xyz, SphereMethod::simplification)) return result;
    result.fallbacks.push_back("simplify: " + (simplified.xyz.empty()
                                                   ? simplified.failure
                                                   : std::to_string(result.non_positive_faces) + " faces not positive"));
    if (!fallback) {
      // Nothing valid to show: report the uncertified projection through the centroid.
      if (simplified.xyz.empty()) finish(central_projection(mesh, vertex_centroid(mesh)), SphereMethod::central);
      return result;
    }
  }
  finish(tutte_lift(mesh, result.fallbacks), SphereMethod::tutte_lift);
  return result;
}

}  // namespace ism
