// Benchmark: ISM's disk maps against CGAL's Tutte (barycentric) parameterizer on the
// largest shared disk meshes, reported as time ratios measured in the same run.
// Both solve the same system (uniform weights, circular arc-length border); ISM's
// time includes its exact orientation check of every triangle.
//
// Usage: ism_bench_param [--shared DIR] [Google Benchmark flags]
#include <benchmark/benchmark.h>

#include <CGAL/Surface_mesh_parameterization/Barycentric_mapping_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Circular_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <iostream>
#include <map>

#include "algorithms/parameterization/disk_map.h"
#include "experiments/bench/bench_support.h"
#include "experiments/support/process_memory.h"
#include "kernel/io/read_mesh.h"

namespace SMP = CGAL::Surface_mesh_parameterization;

namespace {

std::string shared_dir = ISM_SHARED_DIR;

const std::vector<std::string> meshes{"libigl-tutorial-data/face.obj", "libigl-tutorial-data/camelhead.off",
                                      "common-3d-test-models/alligator.obj"};

const ism::Mesh& mesh_named(const std::string& file) {
  static std::map<std::string, ism::Mesh> cache;
  auto it = cache.find(file);
  if (it == cache.end()) it = cache.emplace(file, ism::read_mesh(shared_dir + "/data/meshes/" + file)).first;
  return it->second;
}

void ism_map(benchmark::State& state, const std::string& file, ism::DiskMethod method) {
  const ism::Mesh& mesh = mesh_named(file);
  ism::DiskMapOptions options;
  options.method = method;
  for (auto _ : state) {
    ism::DiskMap map = ism::map_to_disk(mesh, options);
    benchmark::DoNotOptimize(map.uv.data());
    if (!map.locally_injective) state.SkipWithError("map not locally injective");
  }
  state.counters["faces"] = static_cast<double>(mesh.number_of_faces());
}

void cgal_tutte(benchmark::State& state, const std::string& file) {
  ism::Mesh mesh = mesh_named(file);
  auto uv = mesh.add_property_map<ism::Vertex_index, ism::Point_2>("v:uv").first;
  ism::Halfedge_index border;
  for (ism::Halfedge_index h : mesh.halfedges()) {
    if (mesh.is_border(h)) {
      border = h;
      break;
    }
  }
  using Border = SMP::Circular_border_arc_length_parameterizer_3<ism::Mesh>;
  for (auto _ : state) {
    const SMP::Error_code status =
        SMP::parameterize(mesh, SMP::Barycentric_mapping_parameterizer_3<ism::Mesh, Border>(), border, uv);
    if (status != SMP::OK) state.SkipWithError("CGAL parameterization failed");
  }
  state.counters["faces"] = static_cast<double>(mesh.number_of_faces());
}

}  // namespace

int main(int argc, char** argv) {
  ism::experiments::configure_process_memory();
  shared_dir = ism::bench::take_shared_dir(argc, argv, shared_dir);
  for (const std::string& file : meshes) {
    benchmark::RegisterBenchmark(("cgal_tutte/" + file).c_str(), cgal_tutte, file)->Unit(benchmark::kMillisecond);
    for (ism::DiskMethod method : {ism::DiskMethod::tutte, ism::DiskMethod::floater, ism::DiskMethod::harmonic,
                                   ism::DiskMethod::eck, ism::DiskMethod::mean_value, ism::DiskMethod::area_preserving}) {
      benchmark::RegisterBenchmark((std::string("ism_") + ism::to_string(method) + "/" + file).c_str(), ism_map, file, method)
          ->Unit(benchmark::kMillisecond);
    }
  }
  benchmark::Initialize(&argc, argv);
  ism::bench::TimeKeepingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::cout << "\nTime ratio ISM / CGAL Tutte (same mesh, same run; <= 1 means ISM is as fast or faster):\n";
  for (const std::string& file : meshes) {
    const auto cgal = reporter.time_of("cgal_tutte/" + file);
    if (!cgal) continue;
    for (const auto& [name, time] : reporter.times()) {
      if (name.rfind("ism_", 0) == 0 && name.size() > file.size() &&
          name.compare(name.size() - file.size(), file.size(), file) == 0) {
        std::cout << "  " << name << ": " << time / *cgal << "\n";
      }
    }
  }
  benchmark::Shutdown();
  return 0;
}
