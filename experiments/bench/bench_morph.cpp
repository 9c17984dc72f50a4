// Benchmark: the positions of a morph mesh (every node of a map placed on A and on B,
// rounded once to nearest) from kernel/rounded_mean.h's exact expansions, against the
// same positions computed as GMP rationals and rounded with MPFR (the former code), as
// a ratio from one run. The two must agree bit for bit (checked before timing). Map:
// the Kanai tile map of shared bob / donut (66 K cells, built once, untimed).
//
// Usage: ism_bench_morph [--shared DIR] [Google Benchmark flags]
#include <benchmark/benchmark.h>

#include <cstring>
#include <iomanip>
#include <iostream>

#include "algorithms/morph/morph.h"
#include "experiments/bench/bench_support.h"
#include "experiments/bench/bob_donut_map.h"
#include "experiments/support/process_memory.h"
#include "kernel/rounded_mean.h"

namespace {

std::string shared_dir = ISM_SHARED_DIR;

const ism::InterSurfaceMap& map() {
  static const ism::InterSurfaceMap m = ism::bench::bob_donut_kanai_map(shared_dir);
  return m;
}

// The reference: the place's point through rationals, rounded by MPFR.
ism::Point_3 rational_position(const ism::MapPlace& place, const ism::MapMesh& mesh) {
  if (place.kind == ism::MapPlace::Kind::vertex) return mesh.points.at(place.ids[0]);
  const ism::WeightedCorners c = ism::weighted_corners(place, mesh.triangles);
  std::array<std::array<double, 3>, 3> coordinate{};  // by axis, then corner
  for (int k = 0; k < c.count; ++k)
    for (int axis = 0; axis < 3; ++axis) coordinate[axis][k] = mesh.points.at(c.vertices[k])[axis];
  return {ism::rational_weighted_mean(c.weights, coordinate[0], c.count),
          ism::rational_weighted_mean(c.weights, coordinate[1], c.count),
          ism::rational_weighted_mean(c.weights, coordinate[2], c.count)};
}

template <class Position>
std::vector<ism::Point_3> positions(Position&& position) {
  const ism::InterSurfaceMap& m = map();
  std::vector<ism::Point_3> out;
  out.reserve(2 * m.nodes.size());
  for (const ism::MapNode& node : m.nodes) {
    out.push_back(position(node.on_a, m.mesh_a));
    out.push_back(position(node.on_b, m.mesh_b));
  }
  return out;
}

void expansions(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(positions(ism::place_position).size());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * 2 * map().nodes.size()));
}

void rationals(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(positions(rational_position).size());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * 2 * map().nodes.size()));
}

}  // namespace

int main(int argc, char** argv) {
  ism::experiments::configure_process_memory();
  shared_dir = ism::bench::take_shared_dir(argc, argv, shared_dir);
  const std::vector<ism::Point_3> fast = positions(ism::place_position), exact = positions(rational_position);
  if (fast.size() != exact.size() || std::memcmp(fast.data(), exact.data(), fast.size() * sizeof(ism::Point_3)) != 0) {
    std::cerr << "ism_bench_morph: rounded positions differ from the rounded rationals\n";
    return 1;
  }
  benchmark::RegisterBenchmark("positions_expansions/bob_donut", expansions)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("positions_rationals/bob_donut", rationals)->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  ism::bench::TimeKeepingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  const auto e = reporter.time_of("positions_expansions/bob_donut"), r = reporter.time_of("positions_rationals/bob_donut");
  if (e && r)
    std::cout << "\nmorph mesh positions of bob / donut (" << map().nodes.size() << " nodes, the same bits): expansions "
              << std::fixed << std::setprecision(1) << *r / *e << "x faster than rationals\n";
  return 0;
}
