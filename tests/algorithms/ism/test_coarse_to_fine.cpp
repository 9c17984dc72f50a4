// ISM proper end to end (algorithms/pipeline with --method ism): the coarse-to-fine
// optimization certifies every step, the written map certifies, its symmetric stretch
// is lower than Kanai's tile maps from the same features, and the result is
// deterministic. Every validation schedule gives a certified map.
#include <catch2/catch.hpp>

#include "algorithms/map/stretch.h"
#include "algorithms/map/tile_map.h"
#include "algorithms/morph/morph.h"
#include "algorithms/partition/feature_input.h"
#include "algorithms/pipeline/map_pipeline.h"
#include "tests/ism_pairs.h"
#include "tests/test_paths.h"

namespace ism {
namespace {

using test::same_map;
using test::sphere_ellipsoid;
using test::stretch_of;
using Pair = test::MeshPair;

Pair nefertiti_blob() {
  return {read_mesh(test::shared_mesh("cgal/nefertiti.off")), read_mesh(test::shared_mesh("cgal/blob.off")),
          read_feature_pairs(test::fixture("partition/nefertiti_blob.pairs"))};
}

MapPipelineResult run(const Pair& p, MapMethod method, IsmValidation validate = IsmValidation::every_step,
                      IsmMetric metric = IsmMetric::stretch, int threads = 2, bool slide = true) {
  MapPipelineOptions options;
  options.threads = threads;
  options.slide_path_vertices = slide;
  options.method = method;
  options.ism_validate = validate;
  options.metric = metric;
  return compute_map(p.a, p.b, p.features, options);
}

void check_against_kanai(const Pair& p) {
  const MapPipelineResult ism = run(p, MapMethod::ism);
  REQUIRE(ism.certificate.valid);
  REQUIRE(ism.ism);
  const CoarseToFineResult& o = ism.ism->optimization;
  // Every split and accepted move went through the validation layer.
  CHECK(o.steps_certified >= o.splits + o.moves_accepted);
  CHECK(o.moves_accepted > 0);
  CHECK(ism.ism->tile_fallbacks == 0);
  // The optimization lowers the energy it reports, and that energy is the map's.
  CHECK(o.stretch_final < o.stretch_unoptimized);
  const double ism_stretch = stretch_of(ism.map);
  CHECK(ism_stretch == Approx(o.stretch_final).epsilon(1e-6));
  const MapPipelineResult kanai = run(p, MapMethod::kanai);
  REQUIRE(kanai.certificate.valid);
  const double kanai_stretch = stretch_of(kanai.map);
  INFO("ism " << ism_stretch << " (" << ism.map.cell_count() << " cells), kanai " << kanai_stretch << " ("
              << kanai.map.cell_count() << " cells)");
  CHECK(ism_stretch < kanai_stretch);
  // Size: the mutual tessellation stays linear in the inputs.
  CHECK(ism.map.cell_count() <= 10 * (p.a.number_of_faces() + p.b.number_of_faces()));
  // Path vertices slid along their paths, staying in order in both directions a side is
  // drawn, and that lowered the stretch against the arc-length correspondence.
  CHECK(o.path_moves_accepted > 0);
  for (const auto& side : o.path_fractions)
    for (const std::vector<double>& s : side) CHECK_NOTHROW(check_fractions(s));
  const MapPipelineResult fixed = run(p, MapMethod::ism, IsmValidation::every_step, IsmMetric::stretch, 2, false);
  REQUIRE(fixed.certificate.valid);
  CHECK(fixed.ism->optimization.path_moves_accepted == 0);
  INFO("sliding " << ism_stretch << ", fixed " << stretch_of(fixed.map));
  CHECK(ism_stretch < stretch_of(fixed.map));
  // Hard features: each feature's node is its vertex on both meshes.
  REQUIRE(ism.map.has_partition);
  for (std::size_t f = 0; f < p.features.size(); ++f) {
    const MapNode& node = ism.map.nodes[ism.map.partition.feature_nodes[f]];
    CHECK(node.on_a.kind == MapPlace::Kind::vertex);
    CHECK(node.on_a.ids[0] == p.features[f].first);
    CHECK(node.on_b.kind == MapPlace::Kind::vertex);
    CHECK(node.on_b.ids[0] == p.features[f].second);
  }
}

}  // namespace

TEST_CASE("ISM on sphere and ellipsoid: certified every step, lower stretch than Kanai", "[algorithms][ism]") {
  check_against_kanai(sphere_ellipsoid());
}

TEST_CASE("ISM on a pair with boundary: certified every step, lower stretch than Kanai", "[algorithms][ism]") {
  check_against_kanai(nefertiti_blob());
}

TEST_CASE("ISM maps are deterministic and every validation schedule certifies", "[algorithms][ism]") {
  const Pair p = sphere_ellipsoid();
  const MapPipelineResult first = run(p, MapMethod::ism);
  const MapPipelineResult again = run(p, MapMethod::ism);
  CHECK(same_map(first.map, again.map));
  // Global passes run patches on separate threads: one thread gives the same map.
  const MapPipelineResult one_thread = run(p, MapMethod::ism, IsmValidation::every_step, IsmMetric::stretch, 1);
  CHECK(same_map(one_thread.map, first.map));
  CHECK(one_thread.ism->optimization.stretch_final == first.ism->optimization.stretch_final);
  CHECK(one_thread.ism->optimization.moves_accepted == first.ism->optimization.moves_accepted);
  for (const IsmValidation v : {IsmValidation::levels, IsmValidation::end}) {
    const MapPipelineResult r = run(p, MapMethod::ism, v);
    CHECK(r.certificate.valid);
    // Schedules decide what is certified when, not where vertices go.
    CHECK(same_map(r.map, first.map));
    if (v == IsmValidation::end) CHECK(r.ism->optimization.steps_certified < first.ism->optimization.steps_certified);
  }
  const MapPipelineResult conformal = run(p, MapMethod::ism, IsmValidation::every_step, IsmMetric::conformal);
  CHECK(conformal.certificate.valid);
}

TEST_CASE("A slide's reused cells give the map that clipping every cell again gives", "[algorithms][ism]") {
  // nefertiti / blob: 562 + 270 faces, so path points of each mesh cut the other's
  // boundary faces into fans, whose untouched pieces the slides reuse (with their 3D
  // triangle moved, for the sliding vertex's own faces, and unmoved for the other's).
  const Pair p = nefertiti_blob();
  MapPipelineOptions options;
  options.method = MapMethod::ism;
  const MapPipelineResult reused = compute_map(p.a, p.b, p.features, options);
  options.reuse_slide_cells = false;
  const MapPipelineResult clipped = compute_map(p.a, p.b, p.features, options);
  REQUIRE(reused.certificate.valid);
  CHECK(reused.ism->optimization.path_moves_accepted > 0);
  CHECK(same_map(reused.map, clipped.map));
  CHECK(reused.ism->optimization.stretch_final == clipped.ism->optimization.stretch_final);
}

namespace {

// ISM with default options, with or without crossings.
MapPipelineResult run_ism(const Mesh& a, const Mesh& b, const FeaturePairs& pairs, bool cross_paths) {
  MapPipelineOptions options;
  options.method = MapMethod::ism;
  options.cross_paths = cross_paths;
  return compute_map(a, b, pairs, options);
}

}  // namespace

TEST_CASE("Crossings tried and undone leave the map exactly as without them", "[algorithms][ism]") {
  // Every crossing undone must put back the partition, the drawings and the grids'
  // order (which orders the energies' sums), or the optimization that follows drifts
  // in the last bits. So until the first level that keeps one, every level's stretch is
  // the one without crossings, to the bit, and with none kept so is the map.
  for (const Pair& p : {sphere_ellipsoid(), nefertiti_blob()}) {
    const MapPipelineResult kept = run_ism(p.a, p.b, p.features, false);
    const MapPipelineResult crossed = run_ism(p.a, p.b, p.features, true);
    REQUIRE(crossed.certificate.valid);
    const std::vector<CoarseToFineLevel>& with = crossed.ism->optimization.levels;
    const std::vector<CoarseToFineLevel>& without = kept.ism->optimization.levels;
    REQUIRE(with.size() == without.size());
    std::size_t undone = 0, level = 0;
    for (; level < with.size() && with[level].crossings_accepted == 0; ++level) {
      undone += with[level].crossings_rejected;
      CHECK(with[level].stretch_before_sweep == without[level].stretch_before_sweep);
      CHECK(with[level].stretch_after_sweep == without[level].stretch_after_sweep);
    }
    INFO(undone << " crossings undone before level " << level);
    CHECK(undone > 50);
    if (level < with.size()) CHECK(with[level].stretch_before_sweep == without[level].stretch_before_sweep);
    else CHECK(same_map(crossed.map, kept.map));
  }
}

TEST_CASE("ISM with vertices crossing paths moves the partition and the map still certifies", "[algorithms][ism][shared]") {
  // SHREC'07 384 / 398 from their 21 landmarks: its paths, traced on each mesh alone,
  // leave path vertices with one face on a side and path edges with a patch vertex
  // beside them, at every level.
  const std::string s = "surface-maps-via-adaptive-triangulations/shrec/";
  const Mesh a = read_mesh(test::shared_mesh(s + "384.off"));
  const Mesh b = read_mesh(test::shared_mesh(s + "398.off"));
  const FeaturePairs pairs = pair_landmarks(read_landmarks(test::shared_mesh(s + "384.vts")),
                                            read_landmarks(test::shared_mesh(s + "398.vts")), "398.vts");
  const MapPipelineResult kept = run_ism(a, b, pairs, false);
  const MapPipelineResult crossed = run_ism(a, b, pairs, true);
  REQUIRE(kept.certificate.valid);
  REQUIRE(crossed.ism);
  const CoarseToFineResult& o = crossed.ism->optimization;
  CHECK(kept.ism->optimization.crossings_accepted == 0);
  CHECK(o.crossings_accepted > 0);
  // The paths moved on at least one mesh (the map without crossings keeps the
  // partition's), and the tile layout took the moved ones: the written map, whose
  // partition section holds them, certifies with the moved partition's cells.
  CHECK((o.path_vertices[0] != kept.ism->optimization.path_vertices[0] ||
         o.path_vertices[1] != kept.ism->optimization.path_vertices[1]));
  CHECK(o.face_patch != kept.ism->optimization.face_patch);
  CHECK(crossed.certificate.valid);
  CHECK(crossed.map.cell_count() <= 10 * (a.number_of_faces() + b.number_of_faces()));
  for (const auto& side : o.path_fractions)
    for (const std::vector<double>& f : side) CHECK_NOTHROW(check_fractions(f));
  // Here the crossings pay: the stretch falls by a tenth (2.599 -> 2.340 as written).
  CHECK(stretch_of(crossed.map) < 0.95 * stretch_of(kept.map));
  // The energy reported is the written map's, to the drawings' model of the caps
  // between a boundary face's chord and its arc (4e-6 without crossings; the faces
  // pushed over lie between three points of a side, and their caps count more: 1.3e-4).
  CHECK(stretch_of(kept.map) == Approx(kept.ism->optimization.stretch_final).epsilon(1e-5));
  CHECK(stretch_of(crossed.map) == Approx(o.stretch_final).epsilon(1e-3));
}

}  // namespace ism
