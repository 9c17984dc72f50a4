// Benchmark: ISM's exact planar overlay against CGAL's Arrangement_2 overlay (exact
// constructions kernel) of the same two embeddings, as time ratios from one run; and
// ISM's sphere overlay against CGAL's arrangement of the same geodesic arcs. The
// pairs are shared disk meshes mapped onto the unit square by a certified Tutte map
// (so both cover exactly the same domain). CGAL's arrangements of each mesh are built
// outside the timed loop; only CGAL::overlay is timed against ISM's whole overlay,
// and once more with both arrangements built in the timed loop.
//
// End to end, on camelhead + face: the `ism overlay` command as a user runs it (a
// child process: read both meshes and their square maps from OBJ files, certify both
// embeddings, overlay, build and certify the map, write both interpolation meshes)
// against a CGAL harness that reads the same two map files (CGAL::IO::read_OBJ),
// builds both arrangements and overlays them, writing nothing.
//
// Usage: ism_bench_overlay [--shared DIR] [Google Benchmark flags]
#include <benchmark/benchmark.h>

#include <CGAL/Arr_geodesic_arc_on_sphere_traits_2.h>
#include <CGAL/Arr_overlay_2.h>
#include <CGAL/Arr_spherical_topology_traits_2.h>
#include <CGAL/Arrangement_on_surface_2.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/IO/OBJ.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>

#include "algorithms/overlay/overlay.h"
#include "experiments/bench/bench_support.h"
#include "algorithms/parameterization/disk_map.h"
#include "algorithms/parameterization/sphere_map.h"
#include "experiments/support/process_memory.h"
#include "kernel/io/read_mesh.h"
#include "kernel/io/write_mesh.h"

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

void cgal_arrangements_overlay(benchmark::State& state, const std::pair<std::string, std::string>& pair) {
  const Embedded& a = embedded(pair.first);
  const Embedded& b = embedded(pair.second);
  std::size_t faces = 0;
  for (auto _ : state) {
    const Arrangement arrangement_a = arrangement_of(a), arrangement_b = arrangement_of(b);
    Arrangement result;
    CGAL::overlay(arrangement_a, arrangement_b, result);
    faces = result.number_of_faces() - 1;
  }
  state.counters["cells"] = static_cast<double>(faces);
}

// The end-to-end inputs: each mesh's square map written once as an OBJ (x y 0), as
// `ism param --boundary square` writes it, in a fresh folder of the system's temp dir.
struct EndToEnd {
  std::filesystem::path dir;
  std::string mesh_a, mesh_b, uv_a, uv_b;
};

std::map<std::pair<std::string, std::string>, EndToEnd> end_to_end_inputs;  // removed at the end

const EndToEnd& end_to_end(const std::pair<std::string, std::string>& pair) {
  auto it = end_to_end_inputs.find(pair);
  if (it != end_to_end_inputs.end()) return it->second;
  EndToEnd e;
  e.dir = std::filesystem::temp_directory_path() / ("ism_bench_overlay_" + std::to_string(::getpid()));
  std::filesystem::create_directories(e.dir);
  e.mesh_a = shared_dir + "/data/meshes/" + pair.first;
  e.mesh_b = shared_dir + "/data/meshes/" + pair.second;
  e.uv_a = (e.dir / "a_uv.obj").string();
  e.uv_b = (e.dir / "b_uv.obj").string();
  for (const auto& [file, out] : {std::pair{pair.first, e.uv_a}, std::pair{pair.second, e.uv_b}}) {
    const Embedded& m = embedded(file);
    std::vector<ism::Point_3> points;
    for (const ism::Point_2& p : m.uv) points.emplace_back(p.x(), p.y(), 0.0);
    ism::write_obj(out, points, ism::mesh_triangles(m.mesh));
  }
  return end_to_end_inputs.emplace(pair, std::move(e)).first->second;
}

void ism_command(benchmark::State& state, const std::pair<std::string, std::string>& pair) {
  const EndToEnd& e = end_to_end(pair);
  const std::filesystem::path merged = e.dir / "merged.obj", merged_b = e.dir / "merged.b.obj";
  const std::string command = std::string("'") + ISM_BINARY + "' overlay '" + e.uv_a + "' '" + e.uv_b + "' --meshes '" +
                              e.mesh_a + "' '" + e.mesh_b + "' --out '" + merged.string() + "' >/dev/null 2>&1";
  for (auto _ : state) {
    state.PauseTiming();
    std::filesystem::remove(merged);  // the command refuses to overwrite
    std::filesystem::remove(merged_b);
    state.ResumeTiming();
    if (std::system(command.c_str()) != 0) {
      state.SkipWithError("ism overlay failed");
      return;
    }
  }
}

// CGAL's side: read both map files, build the arrangement of each one's edges, overlay.
Arrangement arrangement_from_obj(const std::string& file) {
  std::vector<ism::Exact_kernel::Point_3> points;
  std::vector<std::vector<std::size_t>> faces;
  if (!CGAL::IO::read_OBJ(file, points, faces)) throw std::runtime_error(file + ": CGAL cannot read it");
  std::set<std::pair<std::size_t, std::size_t>> edges;
  for (const auto& face : faces)
    for (std::size_t k = 0; k < face.size(); ++k)
      edges.emplace(std::min(face[k], face[(k + 1) % face.size()]), std::max(face[k], face[(k + 1) % face.size()]));
  std::vector<Traits::X_monotone_curve_2> segments;
  segments.reserve(edges.size());
  for (const auto& [u, v] : edges)
    segments.emplace_back(ism::Exact_point_2(points[u].x(), points[u].y()), ism::Exact_point_2(points[v].x(), points[v].y()));
  Arrangement arrangement;
  CGAL::insert_non_intersecting_curves(arrangement, segments.begin(), segments.end());
  return arrangement;
}

void cgal_read_arrangements_overlay(benchmark::State& state, const std::pair<std::string, std::string>& pair) {
  const EndToEnd& e = end_to_end(pair);
  std::size_t faces = 0;
  for (auto _ : state) {
    const Arrangement a = arrangement_from_obj(e.uv_a), b = arrangement_from_obj(e.uv_b);
    Arrangement result;
    CGAL::overlay(a, b, result);
    faces = result.number_of_faces() - 1;
  }
  state.counters["cells"] = static_cast<double>(faces);
}

}  // namespace

int main(int argc, char** argv) {
  ism::experiments::configure_process_memory();
  shared_dir = ism::bench::take_shared_dir(argc, argv, shared_dir);
  for (const auto& pair : pairs) {
    benchmark::RegisterBenchmark(("ism_overlay/" + label(pair)).c_str(), ism_overlay, pair)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("cgal_overlay/" + label(pair)).c_str(), cgal_overlay, pair)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("cgal_arrangements_overlay/" + label(pair)).c_str(), cgal_arrangements_overlay, pair)
        ->Unit(benchmark::kMillisecond);
  }
  const auto& camel_face = pairs.back();
  benchmark::RegisterBenchmark(("ism_command/" + label(camel_face)).c_str(), ism_command, camel_face)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark(("cgal_read_arrangements_overlay/" + label(camel_face)).c_str(),
                               cgal_read_arrangements_overlay, camel_face)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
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
    const auto built = reporter.time_of("cgal_arrangements_overlay/" + label(pair));
    if (ours && cgal) std::cout << "  " << label(pair) << ": " << *cgal / *ours << "x";
    if (ours && built) std::cout << "; " << *built / *ours << "x over arrangements + overlay (target >= 50)";
    if (ours && (cgal || built)) std::cout << "\n";
  }
  const auto command = reporter.time_of("ism_command/" + label(camel_face));
  const auto harness = reporter.time_of("cgal_read_arrangements_overlay/" + label(camel_face));
  if (command && harness)
    std::cout << "`ism overlay` end to end against CGAL's read + arrangements + overlay, " << label(camel_face) << ": "
              << *harness / *command << "x (issue 12's target >= 10)\n";
  for (const auto& [pair, e] : end_to_end_inputs) std::filesystem::remove_all(e.dir);
  std::cout << "Speed-up of ISM's sphere overlay over CGAL's arrangement of geodesic arcs (same run):\n";
  for (const auto& pair : sphere_pairs) {
    const auto ours = reporter.time_of("ism_sphere_overlay/" + label(pair));
    const auto cgal = reporter.time_of("cgal_sphere_arrangement/" + label(pair));
    if (ours && cgal) std::cout << "  " << label(pair) << ": " << *cgal / *ours << "x\n";
  }
  benchmark::Shutdown();
  return 0;
}
