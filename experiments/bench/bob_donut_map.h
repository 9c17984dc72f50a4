// The benchmarks' real tile map: Kanai's map of shared bob / donut (genus 1) from their
// landmarks, with its partition (66 K cells). Built once per process by whoever asks.
#pragma once

#include <string>

#include "algorithms/partition/feature_input.h"
#include "algorithms/pipeline/map_pipeline.h"
#include "kernel/mesh.h"

namespace ism::bench {

inline InterSurfaceMap bob_donut_kanai_map(const std::string& shared_dir) {
  const std::string dir = shared_dir + "/data/meshes/HomologyInference/";
  const Mesh a = read_mesh(dir + "bob_tri.obj"), b = read_mesh(dir + "donut.obj");
  const FeaturePairs pairs =
      pair_landmarks(read_landmarks(dir + "bob_tri_donut.pinned"), read_landmarks(dir + "donut_bob.pinned"), "donut_bob.pinned");
  MapPipelineOptions options;
  options.method = MapMethod::kanai;
  return compute_map(a, b, pairs, options).map;
}

}  // namespace ism::bench
