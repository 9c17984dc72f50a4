// Benchmark: map building, the step that turns each tile overlay's nodes into rounded
// places on the original meshes (add_overlay and MapBuilder::finish; issue 12's target:
// <= 3 us per cell), with the error-bounded filter (kernel/bounded_real.h) against the
// exact rationals it replaces, as a ratio from one run. Pairs: Kanai's tile maps of
// shared bob / donut (genus 1) and spot / SHREC'07 381 from their landmarks, the
// partition traced once outside the timed loop. The time is the builder's alone
// (TileMapResult::build_seconds, manual time): the embeddings and overlays of the tiles
// are the same work either way. Both maps must be the same bytes, or the run fails.
//
// Usage: ism_bench_map_build [--shared DIR] [Google Benchmark flags]
#include <benchmark/benchmark.h>

#include <iomanip>
#include <iostream>

#include "algorithms/map/tile_map.h"
#include "algorithms/partition/consistent_partition.h"
#include "algorithms/partition/feature_input.h"
#include "experiments/bench/bench_support.h"
#include "experiments/support/process_memory.h"
#include "kernel/io/map_file.h"
#include "kernel/io/read_mesh.h"
#include "validation/partition_certificate.h"

namespace {

std::string shared_dir = ISM_SHARED_DIR;
bool differed = false;  // a filtered map not equal to the exact one: the run fails

struct Pair {
  std::string name, mesh_a, mesh_b, landmarks_a, landmarks_b;
};

const std::vector<Pair> pairs{
    {"bob_donut", "HomologyInference/bob_tri.obj", "HomologyInference/donut.obj",
     "HomologyInference/bob_tri_donut.pinned", "HomologyInference/donut_bob.pinned"},
    {"spot_381", "surface-maps-via-adaptive-triangulations/spot/spot.obj",
     "surface-maps-via-adaptive-triangulations/shrec/381.off",
     "surface-maps-via-adaptive-triangulations/spot/spot_shrec07.pinned",
     "surface-maps-via-adaptive-triangulations/shrec/381.vts"},
};

struct Input {
  ism::Mesh a, b;
  ism::MeshPartition partition;
  std::size_t cells = 0;
  std::string exact_bytes;  // the map from the exact path, to compare against
  std::map<bool, double> seconds;  // mean building seconds, by filtered
};

Input& input(const Pair& pair) {
  static std::map<std::string, Input> cache;
  auto it = cache.find(pair.name);
  if (it != cache.end()) return it->second;
  const std::string dir = shared_dir + "/data/meshes/";
  Input in;
  in.a = ism::read_mesh(dir + pair.mesh_a);
  in.b = ism::read_mesh(dir + pair.mesh_b);
  const ism::FeaturePairs features = ism::pair_landmarks(ism::read_landmarks(dir + pair.landmarks_a),
                                                         ism::read_landmarks(dir + pair.landmarks_b), pair.landmarks_b);
  ism::PartitionOptions options;
  options.validate = [&in](const ism::MeshPartition& p) { return ism::certify_partition(p, in.a, in.b).failure; };
  in.partition = ism::partition_consistently(in.a, in.b, features, options);
  return cache.emplace(pair.name, std::move(in)).first->second;
}

void build(benchmark::State& state, const Pair& pair, bool filtered) {
  Input& in = input(pair);
  ism::TileMapOptions options;
  options.filtered_places = filtered;
  std::string bytes;
  double total = 0;
  for (auto _ : state) {
    const ism::TileMapResult r = ism::map_tiles(in.partition, in.a, in.b, "{}", options);
    state.SetIterationTime(r.build_seconds);
    total += r.build_seconds;
    state.counters["cells"] = static_cast<double>(r.map.cell_count());
    state.counters["nodes_exact"] = static_cast<double>(r.nodes_exact);
    state.counters["us_per_cell"] = 1e6 * r.build_seconds / static_cast<double>(r.map.cell_count());
    in.cells = r.map.cell_count();
    bytes = ism::format_map(r.map);
  }
  in.seconds[filtered] = total / static_cast<double>(state.iterations());
  // The exact path runs first (registration order); the filtered map must equal it.
  if (!filtered) {
    in.exact_bytes = std::move(bytes);
  } else if (!in.exact_bytes.empty() && bytes != in.exact_bytes) {
    differed = true;
    state.SkipWithError("the filtered map differs from the exact path's");
  }
}

}  // namespace

int main(int argc, char** argv) {
  ism::experiments::configure_process_memory();
  shared_dir = ism::bench::take_shared_dir(argc, argv, shared_dir);
  for (const Pair& pair : pairs)
    for (const bool filtered : {false, true})
      benchmark::RegisterBenchmark(((filtered ? "build_filtered/" : "build_exact/") + pair.name).c_str(), build, pair,
                                   filtered)
          ->Unit(benchmark::kMillisecond)
          ->UseManualTime()
          ->Iterations(3);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::cout << "\nmap building, filtered against exact rounding (target: <= 3 us per cell; same bytes):\n";
  for (const Pair& pair : pairs) {
    const Input& in = input(pair);
    if (in.seconds.size() < 2) continue;  // filtered out
    const double exact = in.seconds.at(false), filtered = in.seconds.at(true);
    const double cells = static_cast<double>(in.cells);
    std::cout << "  " << pair.name << " (" << in.cells << " cells): " << std::fixed << std::setprecision(2)
              << 1e6 * filtered / cells << " us per cell filtered, " << 1e6 * exact / cells << " exact, "
              << exact / filtered << "x faster\n";
  }
  return differed ? 1 : 0;
}
