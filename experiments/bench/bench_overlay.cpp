// Benchmark: ISM's exact planar overlay against CGAL's Arrangement_2 overlay (exact
// constructions kernel) of the same two embeddings, as time ratios from one run; and
// ISM's sphere overlay against CGAL's arrangement of the same geodesic arcs. The
// pairs are shared disk meshes mapped onto the unit square by a certified Tutte map
// (so both cover exactly the same domain). CGAL's arrangements of each mesh are built
// outside the timed loop; only CGAL::overlay is timed against ISM's whole overlay.
//
// Usage: ism_bench_overlay [--shared DIR] [Google Benchmark flags]
#include <benchmark/benchmark.h>

#include <CGAL/Arr_geodesic_arc_on_sphere_traits_2.h>
#include <CGAL/Arr_overlay_2.h>
#include <CGAL/Arr_spherical_topology_traits_2.h>
#include <CGAL/Arrangement_on_surface_2.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <iostream>
#include <map>

#include "algorithms/overlay/overlay.h"
#include "experiments/bench/bench_support.h"
#include "algorithms/parameterization/disk_map.h"
#include "algorithms/parameterization/sphere_map.h"
#include "kernel/io/read_mesh.h"

namespace {

using Traits = CGAL::Arr_segment_traits_2<ism::Exact_kernel>;
using Arrangement = CGAL::Arrangement_2<Traits>;

std::string shared_dir = ISM_SHARED_DIR;

struct Embedded {
  ism::Mesh mesh;
  std::vector<ism::Point_2> uv;
};

const std::vector<std::pair<std::string, std::string>> pairs{
    {"cgal/nefertiti.off", "cgal/blob.off"},
    {"common-3d-test-models/alligator.obj", "common-3d-test-models/woody.obj"},
    {"libigl-tutorial-data/camelhead.off", "libigl-tutorial-data/face.obj"},
};

const Embedded& embedded(const std::string& file) {
  static std::map<std::string, Embedded> cache;
  auto it = cache.find(file);
  if (it != cache.end()) return it->second;
  Embedded e{ism::read_mesh(shared_dir + "/data/meshes/" + file), {}};
  ism::DiskMapOptions options;
  options.method = ism::DiskMethod::tutte;
  options.boundary.shape = ism::BoundaryShape::square;
  const ism::DiskMap map = ism::map_to_disk(e.mesh, options);
  if (!map.locally_injective) throw std::runtime_error(file + ": no valid square map");
  e.uv = map.uv;
  return cache.emplace(file, std::move(e)).first->second;
}

Arrangement arrangement_of(const Embedded& e) {
  std::vector<Traits::X_monotone_curve_2> segments;
  for (ism::Edge_index edge : e.mesh.edges()) {
    const ism::Halfedge_index h = e.mesh.halfedge(edge);
    const ism::Point_2& p = e.uv[e.mesh.source(h).idx()];
    const ism::Point_2& q = e.uv[e.mesh.target(h).idx()];
    segments.emplace_back(ism::Exact_point_2(p.x(), p.y()), ism::Exact_point_2(q.x(), q.y()));
  }
  Arrangement arrangement;
  CGAL::insert_non_intersecting_curves(arrangement, segments.begin(), segments.end());
  return arrangement;
}

std::string label(const std::pair<std::string, std::string>& pair) { return pair.first + "+" + pair.second; }

// Sphere pairs: closed genus-0 meshes with certified sphere maps.
const std::vector<std::pair<std::string, std::string>> sphere_pairs{
    {"cgal/sphere.off", "cgal/ellipsoid.off"},
    {"libigl-tutorial-data/decimated-knight.off", "cgal/cactus.off"},
    {"libigl-tutorial-data/bunny.off", "cgal/cow.off"},
};

struct SphereEmbedded {
  ism::Mesh mesh;
  std::vector<ism::Point_3> xyz;
};

const SphereEmbedded& sphere_embedded(const std::string& file) {
  static std::map<std::string, SphereEmbedded> cache;
  auto it = cache.find(file);
  if (it != cache.end()) return it->second;
  SphereEmbedded e{ism::read_mesh(shared_dir + "/data/meshes/" + file), {}};
  const ism::SphereMap map = ism::map_to_sphere(e.mesh);
  if (!map.locally_injective) throw std::runtime_error(file + ": no valid sphere map");
  e.xyz = map.xyz;
  return cache.emplace(file, std::move(e)).first->second;
}

void ism_sphere_overlay(benchmark::State& state, const std::pair<std::string, std::string>& pair) {
  const SphereEmbedded& a = sphere_embedded(pair.first);
  const SphereEmbedded& b = sphere_embedded(pair.second);
  std::size_t cells = 0;
  for (auto _ : state) {
    const ism::MutualTessellation m = ism::overlay_sphere({a.mesh, a.xyz}, {b.mesh, b.xyz});
    cells = m.cells.size();
  }
  state.counters["cells"] = static_cast<double>(cells);
}

// CGAL's arrangement of both maps' geodesic arcs on the sphere (exact kernel).
void cgal_sphere_arrangement(benchmark::State& state, const std::pair<std::string, std::string>& pair) {
  using Traits = CGAL::Arr_geodesic_arc_on_sphere_traits_2<ism::Exact_kernel>;
  using Arrangement = CGAL::Arrangement_on_surface_2<Traits, CGAL::Arr_spherical_topology_traits_2<Traits>>;
  Traits traits;
  auto point = traits.construct_point_2_object();
  auto curve = traits.construct_curve_2_object();
  std::vector<Traits::Curve_2> arcs;
  for (const SphereEmbedded* e : {&sphere_embedded(pair.first), &sphere_embedded(pair.second)}) {
    for (ism::Edge_index edge : e->mesh.edges()) {
      const ism::Halfedge_index h = e->mesh.halfedge(edge);
      const ism::Point_3& p = e->xyz[e->mesh.source(h).idx()];
      const ism::Point_3& q = e->xyz[e->mesh.target(h).idx()];
      using FT = ism::Exact_kernel::FT;
      arcs.push_back(curve(point(FT(p.x()), FT(p.y()), FT(p.z())), point(FT(q.x()), FT(q.y()), FT(q.z()))));
    }
  }
  std::size_t faces = 0;
  for (auto _ : state) {
    Arrangement arrangement(&traits);
    CGAL::insert(arrangement, arcs.begin(), arcs.end());
    faces = arrangement.number_of_faces();
  }
  state.counters["cells"] = static_cast<double>(faces);
}

void ism_overlay(benchmark::State& state, const std::pair<std::string, std::string>& pair) {
  const Embedded& a = embedded(pair.first);
  const Embedded& b = embedded(pair.second);
  std::size_t cells = 0;
  for (auto _ : state) {
    const ism::MutualTessellation m = ism::overlay_planar({a.mesh, a.uv}, {b.mesh, b.uv});
    cells = m.cells.size();
    benchmark::DoNotOptimize(m.nodes.data());
  }
  state.counters["cells"] = static_cast<double>(cells);
}

void cgal_overlay(benchmark::State& state, const std::pair<std::string, std::string>& pair) {
  const Arrangement a = arrangement_of(embedded(pair.first));
  const Arrangement b = arrangement_of(embedded(pair.second));
  std::size_t faces = 0;
  for (auto _ : state) {
    Arrangement result;
    CGAL::overlay(a, b, result);
    faces = result.number_of_faces() - 1;
  }
  state.counters["cells"] = static_cast<double>(faces);
}

}  // namespace

int main(int argc, char** argv) {
  shared_dir = ism::bench::take_shared_dir(argc, argv, shared_dir);
  for (const auto& pair : pairs) {
    benchmark::RegisterBenchmark(("ism_overlay/" + label(pair)).c_str(), ism_overlay, pair)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("cgal_overlay/" + label(pair)).c_str(), cgal_overlay, pair)->Unit(benchmark::kMillisecond);
  }
  for (const auto& pair : sphere_pairs) {
    benchmark::RegisterBenchmark(("ism_sphere_overlay/" + label(pair)).c_str(), ism_sphere_overlay, pair)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("cgal_sphere_arrangement/" + label(pair)).c_str(), cgal_sphere_arrangement, pair)
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  ism::bench::TimeKeepingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::cout << "\nSpeed-up of ISM's overlay over CGAL::overlay (same pair, same run; issue 12's target >= 20):\n";
  for (const auto& pair : pairs) {
    const auto ours = reporter.time_of("ism_overlay/" + label(pair));
    const auto cgal = reporter.time_of("cgal_overlay/" + label(pair));
    if (ours && cgal) std::cout << "  " << label(pair) << ": " << *cgal / *ours << "x\n";
  }
  std::cout << "Speed-up of ISM's sphere overlay over CGAL's arrangement of geodesic arcs (same run):\n";
  for (const auto& pair : sphere_pairs) {
    const auto ours = reporter.time_of("ism_sphere_overlay/" + label(pair));
    const auto cgal = reporter.time_of("cgal_sphere_arrangement/" + label(pair));
    if (ours && cgal) std::cout << "  " << label(pair) << ": " << *cgal / *ours << "x\n";
  }
  benchmark::Shutdown();
  return 0;
}
