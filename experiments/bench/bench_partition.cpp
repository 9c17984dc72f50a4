// Benchmark: the consistent partition (`ism map`'s partition stage: paths traced on
// both meshes, legality certified exactly at the end, validation/partition_certificate.h)
// against issue 12's target, spot <-> SHREC'07 381 from 21 landmarks within 1 s on this
// 2-core machine. The reference, LayoutEmbedding's greedy embedding of a
// 20-vertex layout into one 17K-face mesh (1.8 s here), is not built on this machine,
// so the time is printed against the target. Both path orders: A's (Kanai's) and the
// longer length, which ISM traces as well (algorithms/pipeline/map_pipeline.h).
//
// Usage: ism_bench_partition [--shared DIR] [Google Benchmark flags]
#include <benchmark/benchmark.h>

#include <iomanip>
#include <iostream>

#include "algorithms/partition/feature_input.h"
#include "algorithms/pipeline/certified_partition.h"
#include "experiments/bench/bench_support.h"
#include "experiments/support/process_memory.h"
#include "kernel/io/read_mesh.h"

namespace {

std::string shared_dir = ISM_SHARED_DIR;
constexpr double target_seconds = 1.0;

void partition(benchmark::State& state, bool longer) {
  const std::string sat = shared_dir + "/data/meshes/surface-maps-via-adaptive-triangulations/";
  const ism::Mesh a = ism::read_mesh(sat + "spot/spot.obj"), b = ism::read_mesh(sat + "shrec/381.off");
  const ism::FeaturePairs features = ism::pair_landmarks(ism::read_landmarks(sat + "spot/spot_shrec07.pinned"),
                                                         ism::read_landmarks(sat + "shrec/381.vts"), "381.vts");
  ism::CertifiedPartitionOptions options;
  options.order_by_longer_length = longer;
  for (auto _ : state) {
    const ism::MeshPartition p = ism::certified_partition(a, b, features, options);
    if (!p.legal()) {
      state.SkipWithError("the partition is not certified legal");
      return;
    }
    state.counters["patches"] = static_cast<double>(p.patches.size());
  }
}

}  // namespace

int main(int argc, char** argv) {
  ism::experiments::configure_process_memory();
  shared_dir = ism::bench::take_shared_dir(argc, argv, shared_dir);
  for (const bool longer : {false, true})
    benchmark::RegisterBenchmark(longer ? "partition/spot_381_21/longer" : "partition/spot_381_21/a_length", partition,
                                 longer)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(3)
        ->UseRealTime();
  benchmark::Initialize(&argc, argv);
  ism::bench::TimeKeepingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  std::cout << std::setprecision(3) << "\nthe consistent partition against the " << target_seconds
            << " s target (<= 1 meets it):\n";
  for (const char* order : {"a_length", "longer"}) {
    const auto ms = reporter.time_of(std::string("partition/spot_381_21/") + order);
    if (ms) std::cout << "  spot_381_21, " << order << ": " << *ms / 1e3 << " s, " << *ms / 1e3 / target_seconds << " of the target\n";
  }
  return 0;
}
