// What the stress suite (docs/stress.md) found, kept fixed. Both cases map a shared
// genus-1 mesh to a modified copy of itself, made and paired exactly as ism_stress does.
//  - rotor and its decimated copy, Kanai: two samples of a path within rounding of each
//    other put their disk positions on one point, and no weights embedded the tile
//    ("the embedding of patch 6 on mesh A is not locally injective"). Positions are now
//    spread by rank when they do not turn strictly left (algorithms/map/tile_map.cpp).
//  - pipe and its rigid copy, ISM: the partition joined two features by two paths, the
//    base mesh was not simplicial and the last collapses failed the link condition. ISM's
//    partition now joins each feature pair at most once (simplicial_network).
#include <catch2/catch.hpp>

#include <set>

#include "algorithms/pipeline/certified_partition.h"
#include "algorithms/pipeline/map_pipeline.h"
#include "experiments/stress/closest_point_truth.h"
#include "experiments/stress/feature_choice.h"
#include "experiments/stress/stress_copies.h"
#include "tests/test_paths.h"

namespace ism {
namespace {

using namespace ism::experiments;

TEST_CASE("stress finding: Kanai maps rotor to its decimated copy and certifies", "[stress][tile_map]") {
  const Mesh a = read_mesh_to_map(test::shared_mesh("cgal/rotor.off"));
  const Mesh b = decimated(a, a.number_of_edges() / 2);
  const FeaturePairs features = stress_features(a, b, closest_point_truth(a, b));
  MapPipelineOptions options;
  options.method = MapMethod::kanai;
  const MapPipelineResult result = compute_map(a, b, features, options);
  CHECK(result.certificate.valid);
}

TEST_CASE("stress finding: ISM's partition of pipe and its rigid copy is simplicial, and the map certifies",
          "[stress][ism]") {
  const Mesh a = read_mesh_to_map(test::shared_mesh("cgal/pipe.off"));
  const Mesh b = rigidly_moved(a);
  const FeaturePairs features = stress_features(a, b, same_vertex_truth(a, b));
  // The number of feature pairs joined by more than one path.
  const auto doubled = [&](bool simplicial) {
    CertifiedPartitionOptions partition_options;
    partition_options.simplicial_network = simplicial;
    const MeshPartition partition = certified_partition(a, b, features, partition_options);
    REQUIRE(partition.legal());
    std::set<std::pair<std::uint32_t, std::uint32_t>> joined;
    std::size_t twice = 0;
    for (const PartitionPath& p : partition.paths) twice += !joined.insert({std::min(p.from, p.to), std::max(p.from, p.to)}).second;
    return twice;
  };
  CHECK(doubled(false) > 0);  // Kanai's partition (which needs no base mesh) has them
  CHECK(doubled(true) == 0);
  MapPipelineOptions options;
  options.method = MapMethod::ism;
  const MapPipelineResult result = compute_map(a, b, features, options);
  CHECK(result.certificate.valid);
}

}  // namespace
}  // namespace ism
