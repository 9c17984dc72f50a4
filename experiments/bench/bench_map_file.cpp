// Benchmark: the binary map file against the text form (issue 12's target: >= 3x
// smaller, >= 5x faster to read, lossless both ways), as ratios from one run. Maps: the
// Kanai tile map of shared bob / donut (genus 1, its landmarks; built once, outside the
// timed loops) and the exact brute-force overlay of two dense triangulations of the
// square (tests/brute_force_overlay.h). Reading is timed from bytes in memory (parse
// only), so the disk does not decide the ratio; writing likewise to bytes.
//
// Usage: ism_bench_map_file [--shared DIR] [Google Benchmark flags]
#include <benchmark/benchmark.h>

#include <iomanip>
#include <iostream>

#include "experiments/bench/bench_support.h"
#include "experiments/bench/bob_donut_map.h"
#include "experiments/support/process_memory.h"
#include "kernel/io/map_file.h"
#include "kernel/io/map_file_binary.h"
#include "tests/brute_force_overlay.h"

namespace {

std::string shared_dir = ISM_SHARED_DIR;

struct Forms {
  ism::InterSurfaceMap map;
  std::string text, binary;
};

const Forms& forms(const std::string& name) {
  static std::map<std::string, Forms> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  Forms f;
  if (name == "bob_donut") {
    f.map = ism::bench::bob_donut_kanai_map(shared_dir);
  } else {
    f.map = ism::test::overlay_map(60, 83);
  }
  f.text = ism::format_map(f.map);
  f.binary = ism::format_map_binary(f.map);
  if (ism::format_map(ism::parse_map_binary(f.binary, name)) != f.text) throw std::runtime_error(name + ": binary round trip differs");
  return cache.emplace(name, std::move(f)).first->second;
}

void read_text(benchmark::State& state, const std::string& name) {
  const Forms& f = forms(name);
  for (auto _ : state) benchmark::DoNotOptimize(ism::parse_map(f.text, name).cell_count());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * f.map.cell_count()));
  state.counters["bytes"] = static_cast<double>(f.text.size());
}

void read_binary(benchmark::State& state, const std::string& name) {
  const Forms& f = forms(name);
  for (auto _ : state) benchmark::DoNotOptimize(ism::parse_map_binary(f.binary, name).cell_count());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * f.map.cell_count()));
  state.counters["bytes"] = static_cast<double>(f.binary.size());
}

void write_text(benchmark::State& state, const std::string& name) {
  const Forms& f = forms(name);
  for (auto _ : state) benchmark::DoNotOptimize(ism::format_map(f.map).size());
}

void write_binary(benchmark::State& state, const std::string& name) {
  const Forms& f = forms(name);
  for (auto _ : state) benchmark::DoNotOptimize(ism::format_map_binary(f.map).size());
}

}  // namespace

int main(int argc, char** argv) {
  ism::experiments::configure_process_memory();
  shared_dir = ism::bench::take_shared_dir(argc, argv, shared_dir);
  const std::vector<std::string> names{"bob_donut", "grid60_x_grid83"};
  for (const std::string& name : names) {
    benchmark::RegisterBenchmark(("read_text/" + name).c_str(), read_text, name)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("read_binary/" + name).c_str(), read_binary, name)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("write_text/" + name).c_str(), write_text, name)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("write_binary/" + name).c_str(), write_binary, name)->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  ism::bench::TimeKeepingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  std::cout << "\nbinary against text (targets: >= 3x smaller, >= 5x faster to read):\n";
  for (const std::string& name : names) {
    const Forms& f = forms(name);
    const auto rt = reporter.time_of("read_text/" + name), rb = reporter.time_of("read_binary/" + name);
    const auto wt = reporter.time_of("write_text/" + name), wb = reporter.time_of("write_binary/" + name);
    std::cout << "  " << name << " (" << f.map.cell_count() << " cells): " << std::fixed << std::setprecision(2)
              << static_cast<double>(f.text.size()) / static_cast<double>(f.binary.size()) << "x smaller";
    if (rt && rb) std::cout << ", " << *rt / *rb << "x faster to read";
    if (wt && wb) std::cout << ", " << *wt / *wb << "x faster to write";
    std::cout << "\n";
  }
  return 0;
}
