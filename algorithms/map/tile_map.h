// Kanai's tile-based map (Kanai et al. 2000, "Harmonic mapping" and "Combining two
// embeddings"): a consistent partition (kernel/mesh_partition.h) turned into one
// global mutual tessellation of the two original meshes.
//
// For every patch, the tile of A and the tile of B (the patch cut out along the path
// network, a topological disk) are embedded in the same disk: corner k of an n-sided
// patch at angle 2 pi k / n, the points of side k in between by their arc-length
// fraction along the side's path. Kanai puts sides on the chords of the regular n-gon;
// we put them on the arcs of its circumscribed circle instead, so that every boundary
// point of both tiles lies on one circle and the merged boundary stays convex after
// rounding to doubles, which the exact overlay needs (on a chord, rounded points turn
// by tiny reflex angles). Corners, arc-length spacing and the shared circle are as in
// the paper. One exception: when two of a side's fractions are within rounding of each
// other (a mesh mapped to a copy of itself) and the rounded points do not turn strictly
// left (exact orientation), the side's fractions are blended 95 : 5 with the samples'
// ranks, which spreads them apart; both tiles of the patch get the same positions.
//
// The boundaries are matched once per path, not per tile: along a path, a vertex of A
// at arc-length fraction s corresponds to B's point at the same fraction of B's path
// (and vice versa), so the two tiles on either side of a path see the same points with
// the same exact places. Each tile is refined to hold both meshes' boundary points, the
// interiors are solved by the chosen disk method (Eck et al.'s harmonic weights by
// default, uniform weights as Kanai's fallback, untangling in between), the two tiles
// are overlaid exactly and their cells added to one MapBuilder with the patch as tag.
//
// A patch that is the same triangulation on A and B (algorithms/map/same_triangulation.h,
// its sides matched vertex for vertex) is a mesh and a copy of it: its paths pair the
// chains' vertices by index and B's tile is drawn with A's embedding, so that the two
// drawings are equal rather than equal up to rounding (whose overlay is slivers).
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "algorithms/parameterization/disk_map.h"
#include "kernel/inter_surface_map.h"
#include "kernel/mesh.h"
#include "kernel/mesh_partition.h"

namespace ism {

// What a custom tile embedding sees: the tile (the patch cut out, both meshes'
// boundary points inserted), per tile vertex its refined vertex (-1 for a point that
// only the other mesh has, or a centre added to split a face), and the boundary
// positions on the circle (set for border vertices, (0, 0) elsewhere).
struct TileEmbeddingInput {
  std::size_t patch = 0;
  int side = 0;  // 0 = A, 1 = B
  const Mesh* tile = nullptr;
  std::vector<long> refined_vertex;
  const std::vector<Point_2>* boundary = nullptr;
};

// By side and path: the fraction of each vertex of the path's refined chain (0 first,
// exactly 1 last, strictly increasing, and 1 - s strictly decreasing as rounded).
using PathFractions = std::array<std::vector<std::vector<double>>, 2>;

struct TileMapOptions {
  DiskMethod method = DiskMethod::eck;  // Kanai's harmonic map
  std::function<void(const std::string&)> progress;  // one line per event, may be empty
  // Give up (PreconditionError) once the tiles' overlays hold more cells than this:
  // tiles shaped differently on A and B overlay into up to n * m cells, and a map of
  // tens of millions of cells is better refused than written.
  std::size_t max_cells = 10'000'000;
  // When set, gives each tile's embedding (positions per tile vertex) instead of the
  // disk method, e.g. ISM's optimized charts; an empty result, or one that is not
  // strictly counterclockwise everywhere (exact), falls back to the disk method
  // (counted in TileMapResult::custom_fallbacks).
  std::function<std::vector<Point_2>(const TileEmbeddingInput&)> embed;
  // The validation layer (validation/embedding_certificate.h, wired by the pipeline):
  // each tile side's embedding is certified a bijection onto its boundary polygon
  // before it is overlaid; the failure, empty when certified. A custom embedding that
  // fails falls back to the disk method; a disk map that fails is an error. Unset:
  // tiles are only checked to be strictly counterclockwise (and the final map by its
  // certificate).
  std::function<std::string(const Mesh&, const std::vector<Point_2>&)> certify_embedding;
  // When set, where each path vertex sits along its path instead of its arc-length
  // fraction (ISM slides path vertices along their paths): the boundary correspondence
  // of both tiles of every path. Checked as PathFractions requires (PreconditionError).
  const PathFractions* path_fractions = nullptr;
  // Round nodes through the error-bounded filter first (add_overlay's `filtered`);
  // off only to compare with the exact path, which gives the same map.
  bool filtered_places = true;
};

struct TileMapResult {
  InterSurfaceMap map;  // with its partition (features, paths as node chains, cell patches)
  std::size_t tiles = 0;
  std::size_t crossings = 0;
  std::size_t centroid_splits = 0;
  std::vector<std::string> fallbacks;  // per tile side, repair steps of the disk maps
  std::size_t custom_fallbacks = 0;    // tile sides whose custom embedding was refused
  // Patches whose two tiles are the same triangulation, B's drawn with A's embedding
  // (algorithms/map/same_triangulation.h).
  std::size_t same_triangulation_tiles = 0;
  std::size_t embeddings_certified = 0;  // tile sides certified by certify_embedding
  // Nodes rounded through the filter and from exact rationals, and the seconds spent
  // turning the tile overlays into the map (add_overlay and MapBuilder::finish).
  std::size_t nodes_filtered = 0, nodes_exact = 0;
  double build_seconds = 0;
};

// The tile layout, shared with every embedding drawn in it (algorithms/ism): the
// cumulative arc-length fractions of a refined vertex chain (0 first, exactly 1 last;
// PreconditionError for a path of zero length or a step too short to separate two
// fractions, s or 1 - s as rounded, the two directions a side is drawn in), and the point at `fraction` of side k of an n-sided tile on the unit
// circle (corner k at fraction 0).
std::vector<double> arc_fractions(const Mesh& mesh, const std::vector<std::uint32_t>& chain);
// PreconditionError unless s is what PathFractions requires of one path.
void check_fractions(const std::vector<double>& s);
Point_2 tile_boundary_point(std::size_t k, double fraction, std::size_t n);

// Per patch: whether its faces on refined A and on refined B are the same
// triangulation with the same sides, vertex i of each side's chain on A matched to
// vertex i of the chain on B (match_regions from the first edge of side 0, the patch
// on its left). Combinatorial, so a mesh and a copy of it with moved vertices are
// recognized; a different mesh almost always fails at the first chain length.
std::vector<char> same_triangulation_patches(const MeshPartition& partition);

// \pre partition.legal() (certified); original_a and original_b are the meshes it was computed on.
// \throw PreconditionError when a tile is not a disk bounded by its sides, or a tile
//        embedding cannot be made locally injective (named in the message).
TileMapResult map_tiles(const MeshPartition& partition, const Mesh& original_a, const Mesh& original_b,
                        std::string options_json, const TileMapOptions& options = {});

}  // namespace ism
