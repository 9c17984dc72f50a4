#include "experiments/cli/map_pipeline.h"

#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "algorithms/map/tile_map.h"
#include "algorithms/partition/consistent_partition.h"
#include "kernel/error.h"
#include "validation/partition_certificate.h"

namespace ism::cli {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

}  // namespace

void add_feature_options(CLI::App& cmd, FeatureArgs& args) {
  cmd.add_option("--features", args.features, "feature pairs: one 'iA iB' per line (0-based vertex ids)");
  cmd.add_option("--landmarks-a", args.landmarks_a, "landmarks on A (.vts, .pinned or one id per line)");
  cmd.add_option("--landmarks-b", args.landmarks_b, "landmarks on B, corresponding row by row");
}

FeaturePairs read_features(const FeatureArgs& args, const Mesh& a, const std::string& file_a, const Mesh& b,
                           const std::string& file_b) {
  if (args.features.empty() == (args.landmarks_a.empty() || args.landmarks_b.empty()))
    throw InputError(file_a, "give either --features or both --landmarks-a and --landmarks-b");
  check_partitionable(a, file_a, b, file_b);
  FeaturePairs pairs;
  std::string file = args.features;
  if (!args.features.empty()) {
    pairs = read_feature_pairs(args.features);
  } else {
    pairs = pair_landmarks(read_landmarks(args.landmarks_a), read_landmarks(args.landmarks_b), args.landmarks_b);
    file = args.landmarks_b;
  }
  check_features(pairs, a, b, file);
  return pairs;
}

MapBuild build_kanai_map(const std::string& file_a, const std::string& file_b, const Mesh& a, const Mesh& b,
                         const FeatureArgs& features, const std::string& disk_method) {
  MapBuild build;
  const FeaturePairs pairs = read_features(features, a, file_a, b, file_b);
  auto stage = Clock::now();
  std::cerr << "map: partitioning " << file_a << " and " << file_b << " from " << pairs.size() << " features\n";
  PartitionOptions options;
  options.validate = [&a, &b](const MeshPartition& p) { return certify_partition(p, a, b).failure; };
  options.progress = [](const std::string& line) { std::cerr << "map: " << line << "\n"; };
  MeshPartition partition;
  try {
    partition = partition_consistently(a, b, pairs, options);
  } catch (const PreconditionError& e) {
    throw InputError(file_b, std::string("cannot be partitioned consistently with ") + file_a + ": " + e.what());
  }
  if (!partition.legal)
    throw InputError(file_b, "the partition with " + file_a + " is not legal: " + partition.failure);
  build.inserted_features = partition.inserted_features;
  build.seconds.emplace_back("partition", seconds_since(stage));
  stage = Clock::now();
  nlohmann::ordered_json recorded;
  recorded["method"] = "kanai";
  recorded["disk_method"] = disk_method;
  recorded["features"] = pairs.size();
  recorded["inserted_features"] = partition.inserted_features;
  TileMapOptions tile_options;
  tile_options.method = disk_method_from_string(disk_method);
  tile_options.progress = [](const std::string& line) { std::cerr << "map: " << line << "\n"; };
  std::cerr << "map: " << partition.patches.size() << " patches; embedding and overlaying the tiles\n";
  try {
    TileMapResult tiles = map_tiles(partition, a, b, recorded.dump(), tile_options);
    build.map = std::move(tiles.map);
    build.crossings = tiles.crossings;
    build.centroid_splits = tiles.centroid_splits;
  } catch (const PreconditionError& e) {
    throw InputError(file_b, std::string("the tile maps with ") + file_a + " failed: " + e.what());
  }
  build.seconds.emplace_back("tiles", seconds_since(stage));
  return build;
}

}  // namespace ism::cli
