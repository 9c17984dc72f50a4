// Benchmark: ISM proper (`ism map --method ism`, every step certified, the written map
// certified at the end) end to end from two meshes and their features, against the
// issue's targets (spot <-> SHREC'07 381 from 21 landmarks within 60 s, komainu A <-> B
// within 10 minutes on a 2-core machine) and, on spot <-> 381, against Kanai's tile
// maps from the same landmarks in the same run. One iteration each: a run takes from
// seconds to minutes, and the pipeline is deterministic.
//
// komainu has no landmarks in its source: its 12 feature pairs are
// experiments/data/komainu_fps12.pairs (farthest-point order on A, nearest vertex on B;
// the rule is in the file's header).
//
// Usage: ism_bench_ism [--shared DIR] [Google Benchmark flags]
#include <benchmark/benchmark.h>

#include <iomanip>
#include <iostream>

#include "algorithms/partition/feature_input.h"
#include "algorithms/pipeline/map_pipeline.h"
#include "experiments/bench/bench_support.h"
#include "experiments/support/process_memory.h"

namespace {

std::string shared_dir = ISM_SHARED_DIR;

struct Pair {
  std::string name, mesh_a, mesh_b;
  ism::FeatureFiles features;
  double target_seconds;  // the target for ISM on this 2-core machine
};

std::vector<Pair> pairs() {
  const std::string sat = shared_dir + "/data/meshes/surface-maps-via-adaptive-triangulations/";
  const std::string hi = shared_dir + "/data/meshes/HomologyInference/";
  Pair spot{"spot_381_21", sat + "spot/spot.obj", sat + "shrec/381.off", {}, 60};
  spot.features.landmarks_a = sat + "spot/spot_shrec07.pinned";
  spot.features.landmarks_b = sat + "shrec/381.vts";
  Pair komainu{"komainu_fps12", hi + "komainu_a_25k.obj", hi + "komainu_b_31k.obj", {}, 600};
  komainu.features.pairs = std::string(ISM_SOURCE_DIR) + "/experiments/data/komainu_fps12.pairs";
  return {spot, komainu};
}

void map_pair(benchmark::State& state, const Pair& pair, ism::MapMethod method) {
  const ism::Mesh a = ism::read_mesh_to_map(pair.mesh_a), b = ism::read_mesh_to_map(pair.mesh_b);
  const ism::FeaturePairs features = ism::read_feature_correspondence(pair.features, a, pair.mesh_a, b, pair.mesh_b);
  ism::MapPipelineOptions options;
  options.method = method;
  for (auto _ : state) {
    const ism::MapPipelineResult r = ism::compute_map(a, b, features, options);
    if (!r.certificate.valid) {
      state.SkipWithError(("the map does not certify: " + r.certificate.message).c_str());
      return;
    }
    state.counters["cells"] = static_cast<double>(r.map.cell_count());
    if (r.ism) state.counters["stretch"] = r.ism->optimization.stretch_final;
  }
}

}  // namespace

int main(int argc, char** argv) {
  ism::experiments::configure_process_memory();
  shared_dir = ism::bench::take_shared_dir(argc, argv, shared_dir);
  const std::vector<Pair> all = pairs();
  for (const Pair& pair : all) {
    benchmark::RegisterBenchmark(("ism/" + pair.name).c_str(), map_pair, pair, ism::MapMethod::ism)
        ->Unit(benchmark::kSecond)
        ->Iterations(1)
        ->UseRealTime();
    // Kanai's tiles as the reference where they stay small (komainu's run to millions of cells).
    if (pair.name == "spot_381_21")
      benchmark::RegisterBenchmark(("kanai/" + pair.name).c_str(), map_pair, pair, ism::MapMethod::kanai)
          ->Unit(benchmark::kSecond)
          ->Iterations(1)
          ->UseRealTime();
  }
  benchmark::Initialize(&argc, argv);
  ism::bench::TimeKeepingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  std::cout << std::setprecision(3) << "\nISM's time against the target (<= 1 meets it) and against Kanai (same run):\n";
  for (const Pair& pair : all) {
    const auto ours = reporter.time_of("ism/" + pair.name);
    if (!ours) continue;
    std::cout << "  " << pair.name << ": " << *ours << " s, " << *ours / pair.target_seconds << " of the "
              << pair.target_seconds << " s target";
    if (const auto kanai = reporter.time_of("kanai/" + pair.name)) std::cout << ", " << *ours / *kanai << "x Kanai's time";
    std::cout << "\n";
  }
  return 0;
}
