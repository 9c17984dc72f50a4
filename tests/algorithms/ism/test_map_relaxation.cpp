// The relaxation across the paths (algorithms/ism/map_relaxation.h) on real maps: every
// kept move certified, lower stretch, hard features kept, refused steps undone, a fold
// caught by the per-step validator, the same map on every run.
#include <catch2/catch.hpp>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "algorithms/ism/map_relaxation.h"
#include "algorithms/pipeline/map_pipeline.h"
#include "tests/ism_pairs.h"
#include "validation/map_certificate.h"

namespace ism {
namespace {

MapPipelineResult compute(const test::MeshPair& p, int passes, bool soft) {
  MapPipelineOptions options;
  options.method = MapMethod::ism;
  options.relaxation_passes = passes;
  options.soft_features = soft;
  return compute_map(p.a, p.b, p.features, options);
}

// The sphere / ellipsoid maps the cases share (each takes seconds), computed once.
const MapPipelineResult& shared_map(int passes) {
  static const test::MeshPair p = test::sphere_ellipsoid();
  static const MapPipelineResult plain = compute(p, 0, false), relaxed = compute(p, 1, false);
  return passes == 0 ? plain : relaxed;
}

}  // namespace

TEST_CASE("Relaxing an ISM map across its paths: every kept move certified, lower stretch, hard features kept",
          "[algorithms][ism][relaxation]") {
  const test::MeshPair p = test::sphere_ellipsoid();
  const MapPipelineResult& plain = shared_map(0);
  const MapPipelineResult& relaxed = shared_map(1);
  REQUIRE(plain.certificate.valid);
  REQUIRE(relaxed.certificate.valid);
  REQUIRE(relaxed.ism);
  REQUIRE(relaxed.ism->relaxation);
  const MapRelaxationReport& r = *relaxed.ism->relaxation;
  CHECK(r.moves_kept > 0);
  // Every move that lowered the stretch went through the validation layer: a step per
  // class of independent moves, more only when one was refused.
  CHECK(r.steps_certified > 0);
  CHECK(r.steps_certified <= r.moves_kept + r.moves_uncertified);
  CHECK(r.stretch_before == Approx(test::stretch_of(plain.map)).epsilon(1e-12));
  CHECK(r.stretch_after < r.stretch_before);
  CHECK(r.stretch_after == Approx(test::stretch_of(relaxed.map)).epsilon(1e-12));
  CHECK_FALSE(test::same_map(plain.map, relaxed.map));
  // The paths are gone; the features are still exactly their partners, checked from
  // the nodes, and the map says how it was made.
  CHECK_FALSE(relaxed.map.has_partition);
  MapCertifyOptions with_features;
  with_features.features = p.features;
  CHECK(certify_map(relaxed.map, with_features).valid);
  CHECK(relaxed.map.options_json.find("\"relaxation_passes\":1") != std::string::npos);
  // The same map on every run.
  CHECK(test::same_map(compute(p, 1, false).map, relaxed.map));
}

TEST_CASE("Soft features move in the relaxation", "[algorithms][ism][relaxation]") {
  // One feature pair off by a ring on B: the stretch pulls that vertex of A towards its
  // true partner when it may move.
  test::MeshPair p = test::sphere_ellipsoid();
  const MapPipelineResult& hard = shared_map(0);
  REQUIRE(hard.certificate.valid);
  const std::uint32_t fa = p.features[3].first;
  std::uint32_t neighbour = 0;
  for (const Triangle& t : hard.map.mesh_b.triangles)
    for (int k = 0; k < 3; ++k)
      if (t[k] == p.features[3].second) neighbour = t[(k + 1) % 3];
  p.features[3].second = neighbour;
  const MapPipelineResult soft = compute(p, 1, true);
  REQUIRE(soft.certificate.valid);
  CHECK(soft.map.options_json.find("\"features_kind\":\"soft\"") != std::string::npos);
  MapCertifyOptions with_features;
  with_features.features = p.features;
  const MapCertificate c = certify_map(soft.map, with_features);
  CHECK_FALSE(c.valid);
  CHECK(std::string(to_string(c.check)) == "features");
  INFO("feature vertex " << fa);
  const MapPipelineResult kept = compute(p, 1, false);
  REQUIRE(kept.certificate.valid);
  CHECK(certify_map(kept.map, with_features).valid);
}

TEST_CASE("A relaxation step the validator refuses is undone", "[algorithms][ism][relaxation]") {
  const MapPipelineResult& plain = shared_map(0);
  REQUIRE(plain.certificate.valid);
  InterSurfaceMap map = plain.map;
  MapRelaxationOptions options;
  std::size_t asked = 0;
  options.certify_step = [&asked](const InterSurfaceMap&, const std::vector<std::uint32_t>&) {
    ++asked;
    return false;
  };
  const MapRelaxationReport r = relax_map(map, options);
  CHECK(asked > 0);
  // Each refused class step is followed by its moves one at a time, each refused too.
  CHECK(r.moves_uncertified > 0);
  CHECK(r.moves_uncertified < asked);
  CHECK(r.steps_certified == asked);
  CHECK(r.moves_kept == 0);
  CHECK(test::same_map(map, plain.map));
  CHECK(r.stretch_after == r.stretch_before);
}

// Per face of A: its cells, each as the places of its nodes, sorted (what the face's
// part of the map is, whatever the cells' and nodes' numbering).
std::vector<std::vector<std::string>> cells_by_face_a(const InterSurfaceMap& map) {
  std::vector<std::vector<std::string>> out(map.mesh_a.triangles.size());
  auto place = [](std::ostringstream& s, const MapPlace& p) {
    s << int(p.kind) << ' ' << p.ids[0] << ' ' << p.ids[1] << std::hexfloat;
    for (double w : p.weights) s << ' ' << w;
    s << std::defaultfloat << ';';
  };
  for (std::uint32_t c = 0; c < map.cell_count(); ++c) {
    std::ostringstream s;
    s << map.cell_face_b[c] << ':';
    for (std::uint32_t k = map.cell_offsets[c]; k < map.cell_offsets[c + 1]; ++k) {
      place(s, map.nodes[map.cell_nodes[k]].on_a);
      place(s, map.nodes[map.cell_nodes[k]].on_b);
    }
    out[map.cell_face_a[c]].push_back(s.str());
  }
  for (auto& cells : out) std::sort(cells.begin(), cells.end());
  return out;
}

TEST_CASE("Relaxation moves applied class by class give the map moved one at a time, on any thread count, "
          "and every face they change is certified",
          "[algorithms][ism][relaxation]") {
  const MapPipelineResult& plain = shared_map(0);
  REQUIRE(plain.certificate.valid);
  // B's vertices stay, so every step names faces of A.
  auto relax = [&](bool one_at_a_time, int threads, std::vector<bool>* certified_faces) {
    InterSurfaceMap map = plain.map;
    // A relaxed map's options say so: its steps' certificates then ask for no partition.
    map.options_json = shared_map(1).map.options_json;
    MapRelaxationOptions options;
    options.one_at_a_time = one_at_a_time;
    options.threads = threads;
    options.fixed_b.assign(map.mesh_b.points.size(), true);
    options.certify_step = [certified_faces](const InterSurfaceMap& m, const std::vector<std::uint32_t>& faces) {
      const bool valid = certify_faces(m, faces).valid;
      if (certified_faces && valid)
        for (std::uint32_t f : faces) (*certified_faces)[f] = true;
      return valid;
    };
    const MapRelaxationReport report = relax_map(map, options);
    CHECK(report.moves_kept > 0);
    return map;
  };
  std::vector<bool> certified(plain.map.mesh_a.triangles.size(), false);
  const InterSurfaceMap batched = relax(false, 2, &certified);
  CHECK(certify_map(batched).valid);
  CHECK(test::same_map(batched, relax(true, 1, nullptr)));
  CHECK(test::same_map(batched, relax(false, 1, nullptr)));
  const auto before = cells_by_face_a(plain.map), after = cells_by_face_a(batched);
  std::size_t changed = 0;
  for (std::size_t f = 0; f < before.size(); ++f) {
    if (before[f] == after[f]) continue;
    ++changed;
    INFO("face " << f << " of A changed");
    CHECK(certified[f]);
  }
  CHECK(changed > 0);
}

TEST_CASE("The per-step validator catches a vertex image moved out of its ring's kernel",
          "[algorithms][ism][relaxation]") {
  const MapPipelineResult& relaxed = shared_map(1);
  REQUIRE(relaxed.certificate.valid);
  InterSurfaceMap map = relaxed.map;
  // Vertex 100 of A takes the image of a far vertex of A: its ring folds on B.
  std::uint32_t own = 0, far = 0;
  for (std::uint32_t n = 0; n < map.nodes.size(); ++n) {
    if (map.nodes[n].on_a.kind != MapPlace::Kind::vertex) continue;
    if (map.nodes[n].on_a.ids[0] == 100) own = n;
    if (map.nodes[n].on_a.ids[0] == 10) far = n;
  }
  std::vector<std::uint32_t> ring;
  for (std::uint32_t f = 0; f < map.mesh_a.triangles.size(); ++f)
    for (std::uint32_t v : map.mesh_a.triangles[f])
      if (v == 100) ring.push_back(f);
  REQUIRE(certify_faces(map, ring).valid);
  map.nodes[own].on_b = map.nodes[far].on_b;
  CHECK_FALSE(certify_faces(map, ring).valid);
}

TEST_CASE("swap_meshes twice is the same map", "[algorithms][ism][relaxation]") {
  const MapPipelineResult& relaxed = shared_map(1);
  REQUIRE(relaxed.certificate.valid);
  const InterSurfaceMap swapped = swap_meshes(relaxed.map);
  CHECK(certify_map(swapped).valid);
  CHECK(test::same_map(swap_meshes(swapped), relaxed.map));
}

}  // namespace ism
