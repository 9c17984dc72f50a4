// The stages behind `ism map` and `ism experiment`, shared by both: feature options,
// and the tile-based (Kanai) pipeline from two meshes and features to a map.
#pragma once

#include <chrono>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "algorithms/partition/feature_input.h"
#include "kernel/inter_surface_map.h"
#include "kernel/mesh.h"

namespace ism::cli {

using Clock = std::chrono::steady_clock;

// Wall-clock seconds since `start`, for per-stage timings.
double seconds_since(Clock::time_point start);

struct FeatureArgs {
  std::string features, landmarks_a, landmarks_b;
};

// --features PAIRS | --landmarks-a LA --landmarks-b LB.
void add_feature_options(CLI::App& cmd, FeatureArgs& args);

// The correspondence the options name, checked against both meshes (InputError
// naming the file at fault).
FeaturePairs read_features(const FeatureArgs& args, const Mesh& a, const std::string& file_a, const Mesh& b,
                           const std::string& file_b);

struct MapBuild {
  InterSurfaceMap map;
  std::size_t features = 0;  // given by the user (0 for the sphere method)
  std::size_t crossings = 0, centroid_splits = 0, inserted_features = 0;
  std::vector<std::pair<std::string, double>> seconds;  // per stage, in order
};

// Partition (certified legal) -> tiles -> exact overlays -> one map. InputError when
// the inputs cannot be partitioned or a tile cannot be embedded. With
// validate_every_step the partition's legality is certified after every accepted path.
MapBuild build_kanai_map(const std::string& file_a, const std::string& file_b, const Mesh& a, const Mesh& b,
                         const FeatureArgs& features, const std::string& disk_method,
                         std::size_t max_cells = 10'000'000, bool validate_every_step = false);

// Both meshes mapped to the sphere (certified) and overlaid exactly. InputError when a
// mesh is not closed genus 0 or has no certified sphere map.
MapBuild build_sphere_map(const std::string& file_a, const std::string& file_b, const Mesh& a, const Mesh& b,
                          const std::string& sphere_method);

}  // namespace ism::cli
