// Benchmark: approximate geodesic distances on the Steiner graph (Kanai et al. 2000,
// after Lanthier et al.; algorithms/geodesic/) against CGAL's Surface_mesh_shortest_path
// (Xin and Wang's exact algorithm, here on the Epick kernel), from one source to a fixed
// set of targets, with k = 1 ... 8 Steiner points on every edge. Prints, from one run,
// the relative length error of each k against CGAL and its time against CGAL's (issue
// 12's target: within 1 % of the exact length at >= 50 times less time), and the same
// paths shortened to locally shortest geodesics (path_shortening.h) from k = 0 (the
// edge graph), 1 and 2, the shortening included in their time.
//
// Both sides answer the same question: the distance from the source vertex to each of
// the targets. CGAL builds its sequence tree once and queries each target; the Steiner
// side runs one Dijkstra that stops when every target is reached.
//
// Usage: ism_bench_geodesic [--shared DIR] [Google Benchmark flags]
#include <benchmark/benchmark.h>

#include <CGAL/Surface_mesh_shortest_path.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <random>

#include "algorithms/geodesic/path_shortening.h"
#include "algorithms/geodesic/shortest_path.h"
#include "experiments/bench/bench_support.h"
#include "experiments/support/process_memory.h"
#include "kernel/mesh.h"

namespace {

using Traits = CGAL::Surface_mesh_shortest_path_traits<ism::Kernel, ism::Mesh>;
using ShortestPath = CGAL::Surface_mesh_shortest_path<Traits>;

std::string shared_dir = ISM_SHARED_DIR;
const std::vector<std::string> meshes{"libigl-tutorial-data/bunny.off", "libigl-tutorial-data/fertility.off"};
constexpr int target_count = 24;

struct Problem {
  ism::Mesh mesh;
  ism::Vertex_index source;
  std::vector<ism::Vertex_index> targets;
  std::vector<double> exact;  // CGAL's distances, by target
};

const Problem& problem(const std::string& file) {
  static std::map<std::string, Problem> cache;
  auto it = cache.find(file);
  if (it != cache.end()) return it->second;
  Problem p;
  p.mesh = ism::read_mesh(shared_dir + "/data/meshes/" + file);
  p.source = ism::Vertex_index(0);
  std::mt19937 rng(12345);
  std::uniform_int_distribution<std::uint32_t> pick(1, static_cast<std::uint32_t>(p.mesh.number_of_vertices() - 1));
  while (p.targets.size() < target_count) {
    const ism::Vertex_index v(pick(rng));
    if (std::find(p.targets.begin(), p.targets.end(), v) == p.targets.end()) p.targets.push_back(v);
  }
  ShortestPath sp(p.mesh);
  sp.add_source_point(p.source);
  sp.build_sequence_tree();
  for (ism::Vertex_index t : p.targets) p.exact.push_back(sp.shortest_distance_to_source_points(t).first);
  return cache.emplace(file, std::move(p)).first->second;
}

ism::SteinerGraph graph_with(const ism::Mesh& mesh, int k) {
  ism::SteinerGraphOptions options;
  options.max_points_per_edge = k;
  // A density so high that every edge asks for more than k points: exactly k on each.
  options.mean_edge_length = ism::mean_edge_length(mesh) * 1e-4;
  return ism::build_steiner_graph(mesh, {}, options);
}

// One Dijkstra from the source to all targets. Targets are never passed through (the
// tracer's rule), which can only lengthen a path: the errors below are upper bounds.
std::vector<double> steiner_distances(const ism::SteinerGraph& graph, const Problem& p, bool shorten) {
  ism::PathQuery query;
  query.source = p.source;
  query.targets = p.targets;
  query.stop_at_first_target = false;
  std::vector<double> out;
  for (const auto& path : ism::trace_shortest_paths(graph, query)) {
    if (!path)
      out.push_back(std::numeric_limits<double>::infinity());
    else
      out.push_back(shorten ? ism::shorten_path(*graph.mesh, *path).path.length : path->length);
  }
  return out;
}

constexpr int shortened_up_to = 2;  // k = 0 ... 2 are also run shortened

std::string name_of(const std::string& file, int k, bool shorten) {
  return "steiner_k" + std::to_string(k) + (shorten ? "_shortened/" : "/") + file;
}

void exact(benchmark::State& state, const std::string& file) {
  const Problem& p = problem(file);
  for (auto _ : state) {
    ShortestPath sp(p.mesh);
    sp.add_source_point(p.source);
    sp.build_sequence_tree();
    double sum = 0;
    for (ism::Vertex_index t : p.targets) sum += sp.shortest_distance_to_source_points(t).first;
    benchmark::DoNotOptimize(sum);
  }
}

void steiner(benchmark::State& state, const std::string& file, int k, bool shorten) {
  const Problem& p = problem(file);
  const ism::SteinerGraph graph = graph_with(p.mesh, k);
  for (auto _ : state) benchmark::DoNotOptimize(steiner_distances(graph, p, shorten));
}

}  // namespace

int main(int argc, char** argv) {
  ism::experiments::configure_process_memory();
  shared_dir = ism::bench::take_shared_dir(argc, argv, shared_dir);
  for (const std::string& file : meshes) {
    benchmark::RegisterBenchmark(("cgal_exact/" + file).c_str(), exact, file)->Unit(benchmark::kMillisecond);
    for (int k = 1; k <= 8; ++k)
      benchmark::RegisterBenchmark(name_of(file, k, false).c_str(), steiner, file, k, false)
          ->Unit(benchmark::kMillisecond);
    for (int k = 0; k <= shortened_up_to; ++k)
      benchmark::RegisterBenchmark(name_of(file, k, true).c_str(), steiner, file, k, true)
          ->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  ism::bench::TimeKeepingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  std::cout << "\nSteiner graph against CGAL's exact geodesics, " << target_count
            << " targets (target: <= 1 % error at >= 50x less time):\n";
  for (const std::string& file : meshes) {
    const auto reference = reporter.time_of("cgal_exact/" + file);
    if (!reference) continue;
    const Problem& p = problem(file);
    std::cout << "  " << file << " (" << p.mesh.number_of_faces() << " faces), CGAL " << std::fixed
              << std::setprecision(1) << *reference << " ms:\n";
    for (int run = 0; run < 8 + shortened_up_to + 1; ++run) {
      const bool shorten = run >= 8;
      const int k = shorten ? run - 8 : run + 1;
      const auto time = reporter.time_of(name_of(file, k, shorten));
      if (!time) continue;
      const std::vector<double> d = steiner_distances(graph_with(p.mesh, k), p, shorten);
      double mean = 0, worst = 0;
      for (std::size_t i = 0; i < d.size(); ++i) {
        const double error = (d[i] - p.exact[i]) / p.exact[i];
        mean += error / static_cast<double>(d.size());
        worst = std::max(worst, std::abs(error));
      }
      std::cout << "    k = " << k << (shorten ? ", shortened" : "") << ": mean error " << std::setprecision(3) << 100 * mean << " %, max "
                << 100 * worst << " %, " << std::setprecision(1) << *reference / *time << "x less time\n";
    }
  }
  return 0;
}
