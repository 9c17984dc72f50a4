// Sphere parameterization of a closed genus-0 mesh (Alexa 2002, section 3.2).
//
//  - central: projection through a star point onto the unit sphere, when the mesh is
//    star-shaped (decided exactly, star_point.h);
//  - relaxation: Alexa's spring embedding, every vertex moved to the normalized
//    centroid of its neighbours, with Gumhold's recentering after each round; it
//    stops only when every face is positively oriented (sgn((v0 x v1) . v2), exact),
//    or after a bounded number of rounds;
//  - tutte_lift: always succeeds in exact arithmetic. The star of one vertex v is
//    removed, the remaining disk gets a Tutte map onto a regular polygon in the plane
//    z = 1, and the plane is lifted to the sphere by central (gnomonic) projection,
//    which maps straight edges to great arcs and keeps orientation; v goes to the
//    south pole, beyond every boundary arc, so its faces are positive too.
//  - simplification: Shapiro and Tal's method (simplification_embedding.h), valid at
//    every step and free of the exponential shrinking of Tutte maps;
//  - automatic: central when star-shaped, else relaxation, else simplification,
//    else tutte_lift.
// Faces are positive when det[u_a, u_b, u_c] > 0 (counterclockwise seen from
// outside). An inward-facing mesh (negative volume) is mirrored so that its map is
// positive as well.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "kernel/kernels.h"
#include "kernel/mesh.h"

namespace ism {

enum class SphereMethod { automatic, central, relaxation, simplification, tutte_lift };

const char* to_string(SphereMethod method);
SphereMethod sphere_method_from_string(const std::string& name);

struct SphereMapOptions {
  SphereMethod method = SphereMethod::automatic;
  int max_relaxation_rounds = 3000;  // relaxation gives up after this many rounds
  int check_every = 10;              // rounds between exact orientation checks
  bool allow_fallback = true;        // false: the chosen method's result only
};

struct SphereMap {
  std::vector<Point_3> xyz;  // per vertex, on the unit sphere (rounded to doubles)
  SphereMethod method_used = SphereMethod::automatic;
  bool locally_injective = false;  // every face positively oriented (exact)
  std::size_t non_positive_faces = 0;
  bool star_shaped = false;  // the exact decision, when it was made
  std::vector<std::string> fallbacks;
};

// \pre mesh is closed, connected, of genus 0; \throw PreconditionError otherwise.
SphereMap map_to_sphere(const Mesh& mesh, const SphereMapOptions& options = {});

// Faces whose images are not positively oriented on the sphere, exactly.
std::vector<Face_index> non_positive_sphere_faces(const Mesh& mesh, const std::vector<Point_3>& xyz);

}  // namespace ism
