// Disk parameterization of a mesh with one boundary loop onto a convex domain
// (Alexa 2002, section 3.1; Kanai et al. 2000, "Harmonic mapping").
//
// The boundary is laid on the domain by arc length (boundary_map.h), interior
// vertices by a linear map with the chosen weights (weights.h, linear_map.h) or by
// Gregory et al.'s area-preserving divide and conquer (area_preserving.h). The result
// is then checked exactly; when a triangle is flipped or degenerate the map is
// repaired: local untangling (untangle.h), then Kanai's remedy of uniform weights
// (again with untangling). Every step taken is listed in `fallbacks`. A map whose
// triangles are not all strictly positive is returned with locally_injective = false
// and must not be used as an embedding; validation/ certifies the final result.
#pragma once

#include <string>
#include <vector>

#include "algorithms/parameterization/boundary_map.h"
#include "algorithms/parameterization/weights.h"
#include "kernel/kernels.h"
#include "kernel/mesh.h"

namespace ism {

enum class DiskMethod { tutte, floater, harmonic, eck, mean_value, area_preserving };

const char* to_string(DiskMethod method);
// \throw PreconditionError for an unknown name.
DiskMethod disk_method_from_string(const std::string& name);

struct DiskMapOptions {
  DiskMethod method = DiskMethod::eck;  // Kanai's choice; uniform is the fallback
  BoundarySpec boundary;                // default: unit circle by arc length
  int max_untangle_rounds = 50;         // sweeps of local untangling per attempt
  bool allow_fallback = true;           // false: report the method's own result only
};

struct DiskMap {
  std::vector<Point_2> uv;        // per vertex
  DiskMethod method_used = DiskMethod::tutte;
  bool locally_injective = false;  // every triangle strictly counterclockwise (exact)
  std::size_t non_positive_faces = 0;
  std::vector<std::string> fallbacks;  // one line per repair step, in order
};

// \pre mesh is connected with exactly one boundary loop (a topological disk);
// \throw PreconditionError otherwise, or when the boundary specification is invalid.
DiskMap map_to_disk(const Mesh& mesh, const DiskMapOptions& options = {});

}  // namespace ism
