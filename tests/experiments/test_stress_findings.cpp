// What the stress suite (docs/stress.md) found, kept fixed. Both cases map a shared
// genus-1 mesh to a modified copy of itself, made and paired exactly as ism_stress does.
//  - rotor and its decimated copy, Kanai: two samples of a path within rounding of each
//    other put their disk positions on one point, and no weights embedded the tile
//    ("the embedding of patch 6 on mesh A is not locally injective"). Positions are now
//    spread by rank when they do not turn strictly left (algorithms/map/tile_map.cpp).
//  - pipe and its rigid copy, ISM: the partition joined two features by two paths, the
//    base mesh was not simplicial and the last collapses failed the link condition. ISM's
//    partition now joins each feature pair at most once (simplicial_network).
//  - pipe and its remeshed copy, ISM: a path short on A was followed on B around the
//    handle (a Dehn twist), far longer than on A, and the map sent vertices 32 % of the
//    diagonal from their partners. ISM's partition now orders candidates by the longer
//    of their two scaled lengths (order_by_longer_length).
#include <CGAL/Polygon_mesh_processing/measure.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "algorithms/partition/stretch_lower_bound.h"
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

// Length of path p on side s of a partition, over the root of that mesh's area.
double scaled_length(const MeshPartition& partition, int s, std::size_t p, double area) {
  const PartitionSide& side = partition.side[s];
  const std::vector<std::uint32_t>& chain = side.path_vertices[p];
  double length = 0;
  for (std::size_t k = 0; k + 1 < chain.size(); ++k)
    length += std::sqrt(CGAL::squared_distance(side.refined.point(Vertex_index(chain[k])),
                                               side.refined.point(Vertex_index(chain[k + 1]))));
  return length / std::sqrt(area);
}

TEST_CASE("stress finding: ordered by the longer length, pipe's remeshed copy has no path 14 times as long on B",
          "[stress][partition]") {
  const Mesh a = read_mesh_to_map(test::shared_mesh("cgal/pipe.off"));
  const Mesh b = isotropically_remeshed(a, remeshing_edge_length(a));
  const FeaturePairs features = stress_features(a, b, closest_point_truth(a, b));
  const double area_a = CGAL::to_double(CGAL::Polygon_mesh_processing::area(a));
  const double area_b = CGAL::to_double(CGAL::Polygon_mesh_processing::area(b));
  // The largest ratio of a path's scaled length on B to that on A (a copy of a mesh:
  // about 1 for a path that goes the same way on both).
  const auto worst_ratio = [&](bool longer, std::size_t& deferred) {
    CertifiedPartitionOptions partition_options;
    partition_options.simplicial_network = true;
    partition_options.order_by_longer_length = longer;
    const MeshPartition partition = certified_partition(a, b, features, partition_options);
    REQUIRE(partition.legal());
    deferred = partition.counters.deferred_by_b;
    double worst = 0;
    for (std::size_t p = 0; p < partition.paths.size(); ++p)
      worst = std::max(worst, scaled_length(partition, 1, p, area_b) / scaled_length(partition, 0, p, area_a));
    return worst;
  };
  std::size_t deferred_a = 0, deferred_longer = 0;
  const double by_a = worst_ratio(false, deferred_a), by_longer = worst_ratio(true, deferred_longer);
  INFO("worst B / A length ratio: by A's length " << by_a << ", by the longer " << by_longer);
  CHECK(deferred_a == 0);
  CHECK(deferred_longer > 0);
  CHECK(by_a > 10);                // the finding: a path 14 times as long on B as on A
  CHECK(by_longer < 0.5 * by_a);   // measured: 4.5
}

// The pipeline traces both orders and keeps the partition with the clearly lower bound;
// the bound is a bound: the optimized stretch of the levels it maps never goes below it.
TEST_CASE("stress finding: ISM keeps pipe's partition with the lower stretch bound, and stays above it",
          "[stress][ism][partition]") {
  const Mesh a = read_mesh_to_map(test::shared_mesh("cgal/pipe.off"));
  const Mesh b = isotropically_remeshed(a, remeshing_edge_length(a));
  const FeaturePairs features = stress_features(a, b, closest_point_truth(a, b));
  MapPipelineOptions options;
  options.method = MapMethod::ism;
  const MapPipelineResult result = compute_map(a, b, features, options);
  CHECK(result.certificate.valid);
  INFO("bounds: A's order " << result.stretch_bound_a_length << ", longer " << result.stretch_bound_longer);
  CHECK(result.path_order == PathOrder::longer);
  CHECK(result.stretch_bound_longer - 1 < 0.9 * (result.stretch_bound_a_length - 1));
  REQUIRE(result.ism);
  CHECK(result.ism->optimization.stretch_final >= result.stretch_bound_longer - 1e-9);
  // Forced to A's order, the bound of the twisted partition is the one reported.
  options.path_order = PathOrder::a_length;
  const MapPipelineResult forced = compute_map(a, b, features, options);
  CHECK(forced.path_order == PathOrder::a_length);
  CHECK(forced.stretch_bound_a_length == result.stretch_bound_a_length);
  CHECK(std::isnan(forced.stretch_bound_longer));
  REQUIRE(forced.ism);
  CHECK(forced.ism->optimization.stretch_final >= forced.stretch_bound_a_length - 1e-9);
}

TEST_CASE("a partition of a mesh with itself or with its double has stretch bound 1", "[partition]") {
  const Mesh a = read_mesh_to_map(test::shared_mesh("cgal/pipe.off"));
  const FeaturePairs features = stress_features(a, a, same_vertex_truth(a, a));
  CertifiedPartitionOptions partition_options;
  partition_options.simplicial_network = true;
  const MeshPartition partition = certified_partition(a, a, features, partition_options);
  REQUIRE(partition.legal());
  CHECK(std::abs(partition_stretch_lower_bound(partition) - 1) < 1e-12);
  // Twice as large (exact in doubles, so the same paths): each patch keeps its share of
  // its own surface, and the bound, which compares shares, stays 1.
  Mesh twice = a;
  for (Vertex_index v : twice.vertices()) {
    const Point_3& p = twice.point(v);
    twice.point(v) = Point_3(2 * p.x(), 2 * p.y(), 2 * p.z());
  }
  const MeshPartition scaled = certified_partition(a, twice, features, partition_options);
  REQUIRE(scaled.legal());
  CHECK(std::abs(partition_stretch_lower_bound(scaled) - 1) < 1e-12);
}

}  // namespace
}  // namespace ism
