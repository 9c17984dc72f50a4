// The stages of a map in order, as one library call: from two meshes and their
// feature correspondence to a map and its exact certificate. `ism map` and
// `ism_experiments` both call this; the validation layer is wired here, once.
//
// This room of algorithms/ sits above validation/: it is the only place where the
// algorithms that build a map meet the certificates that check it (the layer
// contract kernel <- algorithms <- validation <- pipeline <- experiments is enforced
// by the targets it links). Options are typed; no file names come in, so a message
// that should name a file is made by describe_failure() from the caller's names.
//
//  - kanai (any genus, closed or with boundary): consistent partition from the
//    features (Schreiner et al. 2004 slides 11-12, certified legal), each pair of tiles
//    embedded in one disk and overlaid exactly, stitched into one mutual tessellation
//    (Kanai et al. 2000);
//  - ism (any genus, closed or with boundary): Schreiner et al. 2004: the certified
//    partition, constrained simplification of both meshes to base meshes of identical
//    connectivity, the coarse-to-fine symmetric-stretch optimization certified at every
//    step (algorithms/ism/coarse_to_fine.h), then the optimized charts overlaid exactly
//    patch by patch into one mutual tessellation;
//  - sphere (closed genus 0): both meshes mapped to the sphere (certified) and overlaid
//    exactly (Alexa 2002, sections 3.2 and 4.4); features are not used.
#pragma once

#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "algorithms/ism/coarse_to_fine.h"
#include "algorithms/ism/map_relaxation.h"
#include "algorithms/parameterization/disk_map.h"
#include "algorithms/parameterization/sphere_map.h"
#include "algorithms/partition/feature_input.h"
#include "algorithms/pipeline/certified_partition.h"
#include "kernel/error.h"
#include "kernel/inter_surface_map.h"
#include "kernel/mesh.h"
#include "validation/map_certificate.h"

namespace ism {

enum class MapMethod { kanai, sphere, ism };
// The order the partition tries candidate paths in (PartitionOptions::
// order_by_longer_length): by A's length, by the longer of both scaled lengths, or
// automatic: for ISM both, keeping one by their bounds on the stretch and the sizes of
// their refined meshes (path_order_choice.h); for Kanai A's (its published numbers).
enum class PathOrder { automatic, a_length, longer };
// "auto", "a", "longer": the names of the CLI's --path-order and of the map's options.
std::string to_string(PathOrder order);
PathOrder path_order_from_string(const std::string& name);
MapMethod map_method_from_string(const std::string& name);  // PreconditionError for an unknown name
std::string to_string(MapMethod method);

struct MapPipelineOptions {
  MapMethod method = MapMethod::kanai;
  DiskMethod disk_method = DiskMethod::eck;                // kanai: Kanai's harmonic tile maps
  SphereMethod sphere_method = SphereMethod::automatic;    // sphere: first certified method
  StepValidation validate = StepValidation::end;           // kanai: the partition's certificate
  IsmMetric metric = IsmMetric::stretch;                   // ism: the energy optimized
  IsmValidation ism_validate = IsmValidation::every_step;  // ism: certify every split and move
  std::size_t max_cells = 10'000'000;                      // refuse maps whose tile overlays grow larger
  int threads = 2;                                         // ism: the two path orders traced, patches optimized and relaxation moves computed at once (same result for any count)
  bool slide_path_vertices = true;                         // ism: path vertices slide along their paths
  bool cross_paths = false;                                // ism: CoarseToFineOptions::cross_paths
  bool reuse_slide_cells = true;                           // ism: CoarseToFineOptions::reuse_slide_cells (tests)
  PathOrder path_order = PathOrder::automatic;             // partition: the order candidate paths are tried in
  // ism: passes of vertex moves on the finished map that may cross the paths
  // (algorithms/ism/map_relaxation.h), each certified; 0: the paths stay.
  int relaxation_passes = 0;
  // ism: features are hard (each feature vertex stays on its partner) or soft (they
  // only shape the partition the map starts from, and move in the relaxation).
  bool soft_features = false;
  std::function<void(const std::string&)> progress;        // one line per event, may be empty
};

// Why no map could be built. `mesh` is the mesh at fault (0 = A, 1 = B); the message
// (what()) names the meshes as "A" and "B".
class MapPipelineError : public PreconditionError {
 public:
  enum class Stage { partition, partition_legality, simplification, optimization, tiles, sphere_topology, sphere_map,
                     sphere_overlay };
  MapPipelineError(Stage stage, int mesh, std::string detail);
  Stage stage() const { return stage_; }
  int mesh() const { return mesh_; }
  const std::string& detail() const { return detail_; }

 private:
  Stage stage_;
  int mesh_;
  std::string detail_;
};

// The same failure as an InputError naming the file at fault and, where it matters,
// the other file: `error: B.off: cannot be partitioned consistently with A.off: ...`.
InputError describe_failure(const MapPipelineError& e, const std::string& file_a, const std::string& file_b);

struct MapPipelineResult {
  InterSurfaceMap map;
  MapCertificate certificate;  // of `map`, exact (validation/map_certificate.h)
  std::size_t features = 0;    // given (0 for the sphere method)
  std::size_t crossings = 0, centroid_splits = 0, inserted_features = 0;
  // Kanai's patches whose two tiles are the same triangulation, B's drawn with A's
  // embedding (algorithms/map/same_triangulation.h).
  std::size_t same_triangulation_tiles = 0;
  // Node evaluations rounded from exact rationals rather than through the error-bounded
  // filter (algorithms/map/map_builder.h): the partition's features and path samples,
  // centroid splits, and the overlay nodes whose bounds proved nothing; every node of a
  // sphere map.
  std::size_t nodes_rounded_exactly = 0;
  // The partition's path order and its lower bound on the stretch; with
  // PathOrder::automatic for ISM, the bound of each order tried (NaN: not tried or
  // not legal).
  PathOrder path_order = PathOrder::a_length;
  double stretch_bound_a_length = std::numeric_limits<double>::quiet_NaN();
  double stretch_bound_longer = std::numeric_limits<double>::quiet_NaN();
  // The vertices of both refined meshes under each order tried (0: not tried or not legal).
  std::size_t refined_vertices_a_length = 0, refined_vertices_longer = 0;
  std::vector<std::pair<std::string, double>> seconds;  // per stage in order, "certify" last
  // ism: the simplification's collapses per side and the coarse-to-fine statistics
  // (charts cleared).
  struct IsmReport {
    std::array<std::size_t, 2> strict_collapses{}, relaxed_collapses{};
    CoarseToFineResult optimization;
    std::size_t tile_fallbacks = 0;  // tiles embedded by the disk method instead of the charts
    // When every patch is the same triangulation on A and B: the symmetric stretch of
    // the optimized charts' map and of the given correspondence's, and whether the
    // latter was kept (lower and certified). NaN when not tried.
    double stretch_optimized_map = std::numeric_limits<double>::quiet_NaN();
    double stretch_same_triangulation = std::numeric_limits<double>::quiet_NaN();
    bool kept_same_triangulation = false;
    std::optional<MapRelaxationReport> relaxation;  // when relaxation_passes > 0
  };
  std::optional<IsmReport> ism;
};

// \pre for kanai: `features` passed check_features and the meshes check_partitionable
//      (algorithms/partition/feature_input.h).
// \throw MapPipelineError when a stage cannot produce its result. A map that is built
//        but does not certify is returned with certificate.valid == false.
MapPipelineResult compute_map(const Mesh& a, const Mesh& b, const FeaturePairs& features,
                              const MapPipelineOptions& options = {});

}  // namespace ism
