// Vertex moves on a finished map that are free to cross the partition's paths: the
// seed's vertex optimization (Schreiner et al. 2004, slides 16-20) applied to the
// mutual tessellation of the full-resolution meshes, where the coarse-to-fine stage
// (coarse_to_fine.h) keeps every vertex inside its patch.
//
// A move of vertex v of A changes only the map on v's one-ring. The ring's image on B
// is laid out in a chart: the faces of B that its cells touch, flattened by mean-value
// coordinates onto a disk (a topological disk is required; otherwise v is skipped), so
// that B's faces are triangles of the chart. The ring's boundary (its link on A) keeps
// its image, the polygon of the link's nodes in the chart; v's image moves to a point p
// strictly inside the kernel of that polygon, and each face (v, a, b) of the ring is
// mapped as the fan from p to the link nodes on its side (a, b): a triangle per
// segment between consecutive nodes, affine onto its chart triangle. The new cells are
// those fan triangles cut by B's faces in the chart, computed exactly in rationals and
// rounded once by the MapBuilder. B's vertices inside the ring get new places on A; the
// link's nodes, and everything outside the ring, stay as they were.
//
// Energies and line searches (steepest descent by central differences, golden section
// on the chord of the kernel) run in doubles on the symmetric stretch of the cells
// the move replaces (algorithms/map/stretch.h). A move is kept only when its stretch
// is lower than the cells it replaces and the validation layer certifies the changed
// map (`certify_step`, wired by the pipeline to validation/map_certificate's
// certify_faces over the ring's faces); otherwise the map stays as it was, and the
// failure is counted. B's vertices move the same way with the roles swapped.
//
// The paths of the partition are not constraints here, so the map loses its
// partition (has_partition = false); vertices marked fixed (the hard features) keep
// their node, so a feature stays on its partner.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "kernel/inter_surface_map.h"

namespace ism {

struct MapRelaxationOptions {
  // Each pass: the movable vertices of A, then those of B, each side in classes of
  // pairwise non-adjacent vertices (greedy in increasing id). A class's moves are
  // computed at once on `threads` threads against the same map and certified as one
  // step (one at a time when that step fails); the map is the same for any count.
  int passes = 1;
  int threads = 1;
  // Each move its own step, computed on the map the moves before it left: the same map
  // (moves of a class are independent), slower; for tests of that claim.
  bool one_at_a_time = false;
  // Per vertex of A and of B: never moved (hard features). Empty: none fixed.
  std::vector<bool> fixed_a, fixed_b;
  int line_searches = 2;      // steepest-descent line searches per vertex
  int line_evaluations = 12;  // golden-section evaluations per line search
  // A ring whose image touches more faces of the other mesh is skipped (a vertex that
  // far from its partner's resolution gains little from one move and costs much).
  std::size_t max_region_faces = 200;
  // The validation layer: whether the map is still certified after a move, given the
  // faces of A (of the map passed) the move changed. Unset: moves are kept unchecked
  // and only the final map's certificate decides.
  std::function<bool(const InterSurfaceMap&, const std::vector<std::uint32_t>& faces_a)> certify_step;
  std::function<void(const std::string&)> progress;  // one line per pass and side, may be empty
};

struct MapRelaxationReport {
  std::size_t moves_tried = 0;        // vertices whose region was laid out
  std::size_t moves_kept = 0;         // lower stretch and certified
  std::size_t moves_uncertified = 0;  // lower stretch, refused by certify_step (undone)
  std::size_t moves_not_lower = 0;    // no position found with lower stretch
  std::size_t regions_skipped = 0;    // boundary vertices, regions too large or not a disk, no kernel point
  std::size_t steps_certified = 0;    // calls of certify_step: one per class, more when one fails
  double stretch_before = 0, stretch_after = 0;  // symmetric stretch of the whole map
  std::vector<double> stretch_after_pass;
  double seconds = 0;
};

// Moves the vertices of both meshes as above; map stays a valid map if it was one and
// certify_step is set. Deterministic: the same map for the same input.
MapRelaxationReport relax_map(InterSurfaceMap& map, const MapRelaxationOptions& options = {});

// The same map with the roles of A and B exchanged (cells keep their node order: they
// are counterclockwise on both meshes). The partition, which names A's paths, is
// dropped.
InterSurfaceMap swap_meshes(InterSurfaceMap map);

}  // namespace ism
