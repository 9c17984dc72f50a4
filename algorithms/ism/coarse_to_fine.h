// ISM's coarse-to-fine optimization of an inter-surface map (Schreiner et al. 2004,
// slides 15-21): from the two base meshes of identical connectivity (the trivial map,
// base triangle to base triangle), vertex splits of A and of B interleaved until both
// are at full resolution; each new vertex is placed from its recorded place, then it
// and its neighbours are moved by line searches inside the kernel of their one-ring to
// lower the symmetric stretch of the map, with occasional global passes.
//
// How the map between the current levels is held. The seed keeps each vertex's place
// on the other mesh and lays out a temporary 2D chart of a vertex's one-ring image to
// move it (slides 17-18). We keep, per patch of the consistent partition, one planar
// chart that both meshes' current levels are drawn in with straight edges: the disk
// whose corners are the patch's features at angles 2 pi k / 3 and whose sides are the
// paths, by arc-length fraction on the arcs between them (the layout of
// algorithms/map/tile_map.h). A vertex's place on the other mesh is where it falls
// among the other mesh's triangles in the chart; the mutual tessellation of the
// current levels is the overlay of the two drawings; moving a vertex of A in the chart
// moves its image on B, which is the seed's vertex optimization in a chart that
// persists instead of one laid out per move. The energy is the symmetric stretch of
// the map A <-> B itself (algorithms/map/stretch.h: each direction weighted by its
// image's area), evaluated on the cells of the local overlay, never a distortion of
// the chart (the seed's critique of intermediate domains is about optimizing the two
// charts separately).
//
// WARNING (a deviation, on purpose for now): features are hard and, unless cross_paths
// is set, paths stay where the partition put them, so a patch vertex moves inside its
// patch and a path vertex slides along its path only (the correspondence along each path is optimized, its place on
// the surface is not); the seed lets vertices cross paths and can treat features as
// soft (slide 13). Energies and line searches run in doubles; every split and accepted
// move is certified exactly through `certify_region` (the validation layer, wired by
// the pipeline): the changed triangles strictly counterclockwise in the chart, hence
// no foldover and the moved vertex strictly inside its kernel. A step that fails is
// repaired (split) or undone (move) and counted, never kept.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "algorithms/ism/constrained_simplification.h"
#include "kernel/kernels.h"
#include "kernel/mesh_partition.h"

namespace ism {

enum class IsmMetric { stretch, conformal };  // slide 21: the stretch aligns features, conformal does not
enum class IsmValidation { every_step, levels, end };

struct CoarseToFineOptions {
  IsmMetric metric = IsmMetric::stretch;
  // every_step: each split and move certified through certify_region (the validation
  // layer); levels: splits and moves decided by the exact orientation predicate here,
  // every level's whole drawing certified through certify_region; end: decided
  // exactly here, certified only by the final map's certificate.
  IsmValidation validate = IsmValidation::every_step;
  int line_directions = 4;   // fixed line searches per vertex optimization (directions k pi / n), after the gradient's
  // After a split the new vertex gets every line search and its neighbours the gradient's
  // and this many fixed ones: they are searched again in every global pass, and on the
  // shared four-legged pairs and cat/horse the full search here doubled the time for a
  // held-out landmark error within its run-to-run spread (docs/ism.md).
  int neighbour_directions = 0;
  int line_evaluations = 9;  // golden-section evaluations per line search
  int final_sweeps = 4;      // global passes at full resolution
  int threads = 2;           // patches optimized at once in global passes (results do not depend on it)
  // Path vertices slide along their paths (once per level, after its global passes,
  // and to repair a split): the correspondence along the paths is optimized instead of
  // fixed by arc length. Off: the paths keep the tile layout's arc-length
  // correspondence. (A slide pass in each of the four final passes lowered spot/391's
  // stretch by 2 % more for 50 % more time.)
  bool slide_path_vertices = true;
  // Vertices cross paths (the seed's freedom, slides 16-20): once per level but the
  // last, after the slides, on A and on B, paths move across one face at a time. A path
  // vertex with one face on a side is lifted off its path into the patch of its other
  // faces (placed inside its new one-ring and optimized there); a path edge is pushed
  // over the face beside it whose third corner is inside that patch (the corner joins
  // the path and slides). A move is kept when the summed energy of the cells whose
  // drawing changed is lower, the moved vertex's faces certify, and the remaining
  // splits can carry the moved path; otherwise it is undone exactly (docs/ism.md).
  // Needs slide_path_vertices. Off: the paths stay where the partition traced them.
  bool cross_paths = false;
  // A slide's evaluations reuse the cells of the pieces it left alone (the same sums in
  // the same order, hence the same map). False: each evaluation clips every cell
  // again; slower, for tests of that claim.
  bool reuse_slide_cells = true;
  // The validation layer: true when every triangle is strictly counterclockwise
  // (validation/chart_certificate.h). Unset: nothing is certified (steps_certified = 0).
  std::function<bool(const std::vector<std::array<Point_2, 3>>&)> certify_region;
  std::function<void(const std::string&)> progress;  // one line per level, may be empty
};

struct CoarseToFineLevel {
  std::size_t vertices_a = 0, vertices_b = 0;
  std::size_t splits = 0, moves_accepted = 0, moves_rejected = 0, steps_certified = 0, repairs = 0;
  std::size_t path_moves_accepted = 0;     // ... of the accepted moves, slides of path vertices
  std::size_t certification_failures = 0;  // steps the certificate refused (undone or repaired)
  // Paths moved across one face at a time (cross_paths: a path vertex lifted off its
  // path, a path edge pushed over a face), kept and undone.
  std::size_t crossings_accepted = 0, crossings_rejected = 0;
  std::size_t reembeddings = 0;     // patches whose mean-value re-embedding lowered the energy
  std::size_t patch_repairs = 0;    // splits repaired by re-embedding their patch (mean-value weights)
  std::size_t uniform_repairs = 0;  // ... of which needed uniform weights
  double stretch_before_sweep = 0, stretch_after_sweep = 0;  // symmetric stretch of the current levels
  // Wall-clock seconds of the level's phases (reported, never used to decide anything):
  // its splits with their local moves, the patch re-embeddings, the global passes, the
  // slide pass of the path vertices.
  double seconds_splits = 0, seconds_reembedding = 0, seconds_sweeps = 0, seconds_slides = 0;
};

struct CoarseToFineResult {
  // By side and refined vertex: the position in its patch's chart (patch vertices;
  // network vertices sit on the chart's boundary, computed by the tile layout).
  std::array<std::vector<Point_2>, 2> chart;
  // By side: the paths and patches at full resolution, the partition's own unless
  // cross_paths moved them (then to be certified again with certify_partition).
  std::array<std::vector<std::vector<std::uint32_t>>, 2> path_vertices;
  std::array<std::vector<int>, 2> face_patch;
  // By side and path: each vertex of path_vertices' fraction along its path, for the
  // tile layout (TileMapOptions::path_fractions).
  std::array<std::vector<std::vector<double>>, 2> path_fractions;
  std::vector<CoarseToFineLevel> levels;  // one per global pass, the last at full resolution
  std::size_t splits = 0, moves_accepted = 0, moves_rejected = 0, steps_certified = 0, path_moves_accepted = 0;
  std::size_t certification_failures = 0;  // steps the certificate refused (undone or repaired)
  std::size_t crossings_accepted = 0;
  std::size_t repairs = 0;                 // splits placed by kernel search or a patch re-embedding
  double stretch_unoptimized = 0;          // full resolution with the recorded places, no moves
  double stretch_final = 0;
};

// \pre partition is legal with triangular patches; simplified[s] = simplify_to_base(
//      partition, s) reached the base mesh on both sides.
// \throw PreconditionError when a patch has a repeated corner, or a level cannot be
//        embedded in its chart even after re-embedding the patch.
CoarseToFineResult optimize_coarse_to_fine(const MeshPartition& partition,
                                           const std::array<ConstrainedSimplification, 2>& simplified,
                                           const CoarseToFineOptions& options = {});

}  // namespace ism
