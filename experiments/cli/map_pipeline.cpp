#include "experiments/cli/map_pipeline.h"

#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "algorithms/map/map_from_overlay.h"
#include "algorithms/map/tile_map.h"
#include "algorithms/overlay/overlay.h"
#include "algorithms/parameterization/sphere_map.h"
#include "validation/embedding_certificate.h"
#include "algorithms/partition/consistent_partition.h"
#include "kernel/error.h"
#include "validation/partition_certificate.h"

namespace ism::cli {
namespace {


std::vector<Point_3> certified_sphere_map(const Mesh& mesh, const std::string& file, const std::string& method) {
  SphereMapOptions options;
  options.method = sphere_method_from_string(method);
  const SphereMap map = map_to_sphere(mesh, options);
  const EmbeddingCertificate certificate = certify_sphere_embedding(mesh, map.xyz);
  if (!certificate.valid) throw InputError(file, "no certified sphere map: " + certificate.failure);
  return map.xyz;
}

}  // namespace

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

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
                         const FeatureArgs& features, const std::string& disk_method, std::size_t max_cells,
                         bool validate_every_step) {
  MapBuild build;
  const FeaturePairs pairs = read_features(features, a, file_a, b, file_b);
  auto stage = Clock::now();
  std::cerr << "map: partitioning " << file_a << " and " << file_b << " from " << pairs.size() << " features\n";
  PartitionOptions options;
  options.validate = [&a, &b](const MeshPartition& p) { return certify_partition(p, a, b).failure; };
  options.validate_every_step = validate_every_step;
  options.validate_step = [&a, &b](const MeshPartition& p) { return certify_partition(p, a, b, false).failure; };
  options.progress = [](const std::string& line) { std::cerr << "map: " << line << "\n"; };
  MeshPartition partition;
  try {
    partition = partition_consistently(a, b, pairs, options);
  } catch (const PreconditionError& e) {
    throw InputError(file_b, std::string("cannot be partitioned consistently with ") + file_a + ": " + e.what());
  }
  if (!partition.legal)
    throw InputError(file_b, "the partition with " + file_a + " is not legal: " + partition.failure);
  build.features = pairs.size();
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
  tile_options.max_cells = max_cells;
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

MapBuild build_sphere_map(const std::string& file_a, const std::string& file_b, const Mesh& mesh_a, const Mesh& mesh_b,
                          const std::string& sphere_method) {
  MapBuild build;
  for (const auto& [mesh, file] : {std::pair<const Mesh&, const std::string&>{mesh_a, file_a}, {mesh_b, file_b}}) {
    if (!CGAL::is_closed(mesh) ||
        static_cast<long>(mesh.number_of_vertices()) - static_cast<long>(mesh.number_of_edges()) +
                static_cast<long>(mesh.number_of_faces()) != 2)
      throw InputError(file, "--method sphere needs a closed genus-0 mesh (use --method kanai)");
  }
  auto start = Clock::now();
  std::cerr << "map: sphere maps of " << file_a << " and " << file_b << "\n";
  const std::vector<Point_3> xyz_a = certified_sphere_map(mesh_a, file_a, sphere_method);
  const std::vector<Point_3> xyz_b = certified_sphere_map(mesh_b, file_b, sphere_method);
  build.seconds.emplace_back("parameterize", seconds_since(start));
  start = Clock::now();
  std::cerr << "map: exact overlay on the sphere\n";
  const MutualTessellation m = overlay_sphere({mesh_a, xyz_a}, {mesh_b, xyz_b});
  build.crossings = m.crossings;
  build.seconds.emplace_back("overlay", seconds_since(start));
  start = Clock::now();
  nlohmann::ordered_json options;
  options["method"] = "sphere";
  options["sphere_method"] = sphere_method;
  try {
    build.map = map_from_sphere_overlay(m, mesh_a, mesh_b, options.dump(), &build.centroid_splits);
  } catch (const PreconditionError& e) {
    throw InputError(file_b, std::string("the sphere overlay with ") + file_a + " gives no map: " + e.what());
  }
  build.seconds.emplace_back("build_map", seconds_since(start));
  return build;
}

}  // namespace ism::cli
