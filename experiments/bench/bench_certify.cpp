// Benchmark: map certification throughput (cells per second, reported as
// items_per_second; issue 7 asks for >= 1 million on this 2-core machine). Maps: the
// identity maps of the largest shared meshes, the exact brute-force overlay of two
// dense triangulations of the square (tests/brute_force_overlay.h), and a real tile
// map with its partition (Kanai's, shared bob / donut from their landmarks: the
// partition's checks run too), all built outside the timed loop. Each run also requires the map to certify. Rates are per wall-clock
// second (UseRealTime), so the two-thread runs are not flattered by per-thread CPU time
// and a loaded machine shows as slower.
//
// Usage: ism_bench_certify [--shared DIR] [Google Benchmark flags]
#include <benchmark/benchmark.h>

#include <functional>
#include <iostream>
#include <map>

#include "experiments/bench/bench_support.h"
#include "experiments/bench/bob_donut_map.h"
#include "experiments/support/process_memory.h"
#include "kernel/io/read_mesh.h"
#include "tests/brute_force_overlay.h"
#include "validation/map_certificate.h"

namespace {

std::string shared_dir = ISM_SHARED_DIR;

const std::vector<std::string> meshes{
    "libigl-tutorial-data/face.obj",
    "HomologyInference/komainu_b_31k.obj",
    "cgal/elephant.off",
};

const ism::InterSurfaceMap& identity_of(const std::string& file) {
  static std::map<std::string, ism::InterSurfaceMap> cache;
  auto it = cache.find(file);
  if (it != cache.end()) return it->second;
  const ism::TriangleSoup soup = ism::read_triangle_soup(shared_dir + "/data/meshes/" + file);
  return cache.emplace(file, ism::test::identity_map(soup.points, soup.triangles)).first->second;
}

const ism::InterSurfaceMap& bob_donut_tile_map() {
  static const ism::InterSurfaceMap map = ism::bench::bob_donut_kanai_map(shared_dir);
  return map;
}

void run(benchmark::State& state, const ism::InterSurfaceMap& map, int threads) {
  ism::MapCertifyOptions options;
  options.threads = threads;
  for (auto _ : state) {
    const ism::MapCertificate c = ism::certify_map(map, options);
    if (!c.valid) {
      state.SkipWithError(c.message.c_str());
      return;
    }
    benchmark::DoNotOptimize(c.fan_triangles);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * map.cell_count()));
  state.counters["cells"] = static_cast<double>(map.cell_count());
}

void certify_identity(benchmark::State& state, const std::string& file, int threads) { run(state, identity_of(file), threads); }

const ism::InterSurfaceMap& overlay_of(int n, int m) {
  static std::map<std::pair<int, int>, ism::InterSurfaceMap> cache;
  auto it = cache.find({n, m});
  if (it == cache.end()) it = cache.emplace(std::make_pair(n, m), ism::test::overlay_map(n, m)).first;
  return it->second;
}

void certify_overlay(benchmark::State& state, int n, int m, int threads) { run(state, overlay_of(n, m), threads); }

void certify_tile_map(benchmark::State& state, int threads) { run(state, bob_donut_tile_map(), threads); }

}  // namespace

int main(int argc, char** argv) {
  ism::experiments::configure_process_memory();
  shared_dir = ism::bench::take_shared_dir(argc, argv, shared_dir);
  for (int threads : {1, 2}) {
    const std::string suffix = "/threads:" + std::to_string(threads);
    for (const std::string& file : meshes)
      benchmark::RegisterBenchmark(("certify_identity/" + file + suffix).c_str(), certify_identity, file, threads)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    benchmark::RegisterBenchmark(("certify_overlay/grid60_x_grid83" + suffix).c_str(), certify_overlay, 60, 83, threads)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("certify_tile_map/bob_donut_kanai" + suffix).c_str(), certify_tile_map, threads)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  benchmark::Initialize(&argc, argv);
  ism::bench::TimeKeepingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  // Per map: cells per second on one thread against issue 12's 5 million, and the
  // two-thread speed-up against its 1.8, both from this run.
  std::cout << "\nCertification rates (issue 12's targets: >= 5 M cells/s on one thread, >= 1.8x on two):\n";
  // The maps' cell counts are read only for benchmarks that ran (a filter may have
  // skipped the others, whose maps were then never built).
  std::vector<std::pair<std::string, std::function<std::size_t()>>> maps;
  for (const std::string& file : meshes)
    maps.emplace_back("certify_identity/" + file, [file] { return identity_of(file).cell_count(); });
  maps.emplace_back("certify_overlay/grid60_x_grid83", [] { return overlay_of(60, 83).cell_count(); });
  maps.emplace_back("certify_tile_map/bob_donut_kanai", [] { return bob_donut_tile_map().cell_count(); });
  for (const auto& [name, cells] : maps) {
    const auto one = reporter.time_of(name + "/threads:1"), two = reporter.time_of(name + "/threads:2");
    if (!one) continue;
    // Times are in the benchmarks' unit, milliseconds.
    std::cout << "  " << name << ": " << double(cells()) / *one / 1e3 << " M cells/s on one thread;";
    if (two) std::cout << " " << *one / *two << "x on two";
    std::cout << "\n";
  }
  benchmark::Shutdown();
  return 0;
}
