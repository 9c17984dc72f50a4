// `ism map A B --method sphere|kanai ... --out M.ismap`: a bijective map between two
// meshes, certified exactly (validation/map_certificate.h) before it is written. The
// stages and their order are the library's (algorithms/pipeline/map_pipeline.h); this
// command reads the files, names them in messages and writes the result.
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "algorithms/pipeline/map_pipeline.h"
#include "experiments/cli/certificate_json.h"
#include "experiments/cli/commands.h"
#include "experiments/cli/count_option.h"
#include "experiments/cli/feature_options.h"
#include "experiments/cli/output_guard.h"
#include "kernel/error.h"
#include "kernel/io/map_file.h"
#include "kernel/mesh_hash.h"
#include "kernel/stopwatch.h"
#include "kernel/thread_limit.h"

namespace ism::cli {
namespace {


struct MapArgs {
  std::string a, b, out, method = "kanai", sphere_method = "auto", disk_method = "eck";
  FeatureFiles features;
  bool json = false, write_uncertified = false, cross_paths = false;
  std::size_t max_cells = 10'000'000;
  int threads = 2;
  std::string validate;  // empty: every-step for ism, end for kanai
  std::string metric = "stretch";
  std::string path_vertices = "slide";
  std::string path_order = "auto";
  int relax = 0;
  std::string features_kind = "hard";
};

nlohmann::ordered_json ism_summary(const MapPipelineResult::IsmReport& r) {
  nlohmann::ordered_json j;
  j["collapses_a"] = {{"strict", r.strict_collapses[0]}, {"relaxed", r.relaxed_collapses[0]}};
  j["collapses_b"] = {{"strict", r.strict_collapses[1]}, {"relaxed", r.relaxed_collapses[1]}};
  const CoarseToFineResult& o = r.optimization;
  j["splits"] = o.splits;
  j["moves_accepted"] = o.moves_accepted;
  j["path_moves_accepted"] = o.path_moves_accepted;
  j["crossings_accepted"] = o.crossings_accepted;
  j["moves_rejected"] = o.moves_rejected;
  j["steps_certified"] = o.steps_certified;
  j["certification_failures"] = o.certification_failures;
  j["repairs"] = o.repairs;
  j["tile_fallbacks"] = r.tile_fallbacks;
  if (!std::isnan(r.stretch_same_triangulation))
    j["same_triangulation"] = {{"stretch_optimized_map", r.stretch_optimized_map},
                               {"stretch_given", r.stretch_same_triangulation},
                               {"kept", r.kept_same_triangulation}};
  j["stretch_unoptimized"] = o.stretch_unoptimized;
  j["stretch_optimized"] = o.stretch_final;
  nlohmann::ordered_json levels = nlohmann::ordered_json::array();
  for (const CoarseToFineLevel& l : o.levels)
    levels.push_back({{"vertices_a", l.vertices_a}, {"vertices_b", l.vertices_b}, {"splits", l.splits},
                      {"moves_accepted", l.moves_accepted}, {"path_moves_accepted", l.path_moves_accepted},
                      {"moves_rejected", l.moves_rejected},
                      {"crossings_accepted", l.crossings_accepted}, {"crossings_rejected", l.crossings_rejected},
                      {"steps_certified", l.steps_certified}, {"repairs", l.repairs},
                      {"stretch_before", l.stretch_before_sweep}, {"stretch_after", l.stretch_after_sweep},
                      {"seconds", {{"splits", l.seconds_splits}, {"reembedding", l.seconds_reembedding},
                                   {"sweeps", l.seconds_sweeps}, {"slides", l.seconds_slides}}}});
  j["levels"] = levels;
  if (r.relaxation) {
    const MapRelaxationReport& x = *r.relaxation;
    j["relaxation"] = {{"moves_tried", x.moves_tried},         {"moves_kept", x.moves_kept},
                       {"moves_uncertified", x.moves_uncertified}, {"moves_not_lower", x.moves_not_lower},
                       {"regions_skipped", x.regions_skipped},  {"steps_certified", x.steps_certified},
                       {"stretch_before", x.stretch_before},    {"stretch_after", x.stretch_after},
                       {"stretch_after_pass", x.stretch_after_pass}, {"seconds", x.seconds}};
  }
  return j;
}

int run_map(const MapArgs& args) {
  const Stopwatch total;
  refuse_overwriting(args.out, {args.a, args.b, args.features.pairs, args.features.landmarks_a,
                                args.features.landmarks_b});
  require_writable_file(args.out);
  Stopwatch stage;
  // Every step of the command, not only ism's, stays under --threads.
  set_thread_limit(args.threads);
  const Mesh mesh_a = read_mesh_to_map(args.a);
  const Mesh mesh_b = read_mesh_to_map(args.b);
  const double read_seconds = stage.seconds();
  MapPipelineOptions options;
  options.method = map_method_from_string(args.method);
  options.disk_method = disk_method_from_string(args.disk_method);
  options.sphere_method = sphere_method_from_string(args.sphere_method);
  options.validate = args.validate == "every-step" ? StepValidation::every_step : StepValidation::end;
  options.metric = args.metric == "conformal" ? IsmMetric::conformal : IsmMetric::stretch;
  options.threads = args.threads;
  options.slide_path_vertices = args.path_vertices == "slide";
  options.cross_paths = args.cross_paths;
  if (args.cross_paths && args.path_vertices != "slide")
    throw PreconditionError("--cross-paths needs --path-vertices slide (a pushed vertex slides along its new path)");
  options.path_order = path_order_from_string(args.path_order);
  options.relaxation_passes = args.relax;
  options.soft_features = args.features_kind == "soft";
  if (options.method != MapMethod::ism && (args.relax > 0 || options.soft_features || args.cross_paths))
    throw PreconditionError("--relax, --cross-paths and --features-kind soft are options of --method ism");
  options.ism_validate = args.validate == "end"      ? IsmValidation::end
                         : args.validate == "levels" ? IsmValidation::levels
                                                     : IsmValidation::every_step;
  options.max_cells = args.max_cells;
  options.progress = [](const std::string& line) { std::cerr << "map: " << line << "\n"; };
  FeaturePairs features;
  if (options.method != MapMethod::sphere)
    features = read_feature_correspondence(args.features, mesh_a, args.a, mesh_b, args.b);
  MapPipelineResult build;
  try {
    build = compute_map(mesh_a, mesh_b, features, options);
  } catch (const MapPipelineError& e) {
    throw describe_failure(e, args.a, args.b);
  }
  const MapCertificate& certificate = build.certificate;
  stage.restart();
  const bool write = certificate.valid || args.write_uncertified;
  if (write) write_map(args.out, build.map);
  const double write_seconds = stage.seconds();

  if (args.json) {
    nlohmann::ordered_json j;
    j["method"] = args.method;
    j["mesh_a"] = {{"file", args.a}, {"hash", hash_hex(build.map.mesh_a.hash)}};
    j["mesh_b"] = {{"file", args.b}, {"hash", hash_hex(build.map.mesh_b.hash)}};
    j["nodes"] = build.map.nodes.size();
    j["cells"] = build.map.cell_count();
    j["crossings"] = build.crossings;
    j["patches"] = build.map.has_partition ? build.map.partition.patches : 0;
    j["paths"] = build.map.has_partition ? build.map.partition.paths.size() : 0;
    j["inserted_features"] = build.inserted_features;
    j["centroid_splits"] = build.centroid_splits;
    j["same_triangulation_tiles"] = build.same_triangulation_tiles;
    j["nodes_rounded_exactly"] = build.nodes_rounded_exactly;
    if (build.features > 0) {
      // The partition's order and its lower bound on the stretch (null: not traced).
      const auto bound = [](double x) { return std::isnan(x) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(x); };
      j["path_order"] = to_string(build.path_order);
      j["stretch_bound"] = {{"a", bound(build.stretch_bound_a_length)}, {"longer", bound(build.stretch_bound_longer)}};
      const auto count = [](std::size_t n) { return n == 0 ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(n); };
      j["refined_vertices"] = {{"a", count(build.refined_vertices_a_length)}, {"longer", count(build.refined_vertices_longer)}};
    }
    j["certified"] = certificate.valid;
    j["certificate"] = certificate_summary(certificate);
    if (build.ism) j["ism"] = ism_summary(*build.ism);
    nlohmann::ordered_json seconds;
    seconds["read"] = read_seconds;
    for (const auto& [name, value] : build.seconds) seconds[name] = value;
    seconds["write"] = write_seconds;
    j["seconds"] = seconds;
    j["total_seconds"] = total.seconds();
    j["output"] = write ? nlohmann::ordered_json(args.out) : nlohmann::ordered_json(nullptr);
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << (certificate.valid ? "certified" : "NOT certified") << ": " << build.map.cell_count() << " cells, "
              << build.map.nodes.size() << " nodes";
    if (build.map.has_partition) std::cout << ", " << build.map.partition.patches << " patches";
    std::cout << "\n";
    if (!certificate.valid) std::cout << "  " << certificate.message << "\n";
    // What a user can do about it. Kanai's tiles are embedded one at a time, and where
    // A's and B's path vertices and drawings nearly agree without agreeing (a mesh and
    // a noised copy of it whose paths were traced differently, docs/stress.md; patches
    // that are the same triangulation are drawn once) their overlay holds cells
    // thinner than the map's doubles can place; ISM's drawings are optimized together.
    if (!certificate.valid && args.method == "kanai" && certificate.check == MapCheck::cell_orientation)
      std::cout << "  Kanai's independently embedded tiles can overlay into cells too thin to round "
                   "(a mesh and a noised copy of it often do); --method ism usually maps such pairs\n";
    if (write) std::cout << "wrote " << args.out << "\n";
    else if (!certificate.valid) std::cout << "nothing written (--write-uncertified writes it anyway)\n";
  }
  return certificate.valid ? 0 : 1;
}

}  // namespace

void add_map_command(CLI::App& app, Action& run) {
  auto args = std::make_shared<MapArgs>();
  CLI::App* cmd = app.add_subcommand("map", "compute and certify a bijective map between two meshes");
  cmd->add_option("A", args->a, "first mesh (OBJ, OFF, PLY, STL)")->required();
  cmd->add_option("B", args->b, "second mesh, same genus and boundary count")->required();
  cmd->add_option("--method", args->method,
                  "ism (Schreiner et al. 2004, any genus, needs features), kanai (tile maps, any genus, needs "
                  "features) or sphere (closed genus 0)")
      ->capture_default_str()->check(CLI::IsMember({"ism", "kanai", "sphere"}));
  cmd->add_option("--metric", args->metric, "ism: the energy optimized, stretch (symmetric L2) or conformal")
      ->capture_default_str()->check(CLI::IsMember({"stretch", "conformal"}));
  cmd->add_option("--path-vertices", args->path_vertices,
                  "ism: path vertices slide along their paths to lower the energy (slide) or keep their "
                  "arc-length fraction (fixed)")
      ->capture_default_str()->check(CLI::IsMember({"slide", "fixed"}));
  cmd->add_option("--path-order", args->path_order,
                  "partition: candidate paths in increasing length on A (a), or in increasing order of the longer "
                  "of their lengths on A and B, each over the root of its area (longer); auto: ism traces both and "
                  "keeps the one with the clearly lower stretch bound (or, when one refines the meshes into a quarter more "
                  "vertices, the other), kanai uses a")
      ->capture_default_str()->check(CLI::IsMember({"auto", "a", "longer"}));
  cmd->add_flag("--cross-paths", args->cross_paths,
                "ism: at every coarse level (not at full resolution), paths move across one face at a time (a path "
                "vertex lifted off its path, or a path edge pushed over the face beside it), kept where the stretch "
                "falls; the map's partition is then the moved one, certified again. Needs --path-vertices slide");
  cmd->add_option("--relax", args->relax,
                  "ism: passes of vertex moves on the finished map that may cross the partition's paths, each "
                  "move certified (0: the paths stay)")
      ->capture_default_str()->check(CLI::Range(0, 100));
  cmd->add_option("--features-kind", args->features_kind,
                  "ism: hard (every feature vertex stays on its partner) or soft (features shape the partition "
                  "the map starts from and then move in the relaxation)")
      ->capture_default_str()->check(CLI::IsMember({"hard", "soft"}));
  add_feature_options(*cmd, args->features);
  cmd->add_option("--disk-method", args->disk_method, "tile embedding: eck, tutte, floater, harmonic, meanvalue, area")
      ->capture_default_str()->check(CLI::IsMember({"tutte", "floater", "harmonic", "eck", "meanvalue", "area"}));
  cmd->add_option("--sphere-method", args->sphere_method, "sphere map: auto, central, relaxation, simplify, tutte-lift")
      ->capture_default_str()->check(CLI::IsMember({"auto", "central", "relaxation", "simplify", "tutte-lift"}));
  cmd->add_option("--validate", args->validate,
                  "ism: certify every split and move exactly (every-step, the default), each level (levels) or "
                  "only the final map (end); kanai: the partition's legality at the end (default) or after every "
                  "accepted path (every-step)")
      ->check(CLI::IsMember({"end", "every-step", "levels"}));
  cmd->add_option("--max-cells", args->max_cells, "kanai: refuse a map with more cells than this")
      ->capture_default_str()->check(positive_count(1'000'000'000'000ull));
  cmd->add_option("--threads", args->threads, "the most threads the command runs at once: ism's two path orders, patches in global passes and relaxation moves, Kanai's and the sphere's overlays, the certificate (the map is the same for any count)")
      ->capture_default_str()->check(positive_count(256));
  cmd->add_option("--out", args->out, "the map file to write: binary when it ends in .ismapb, text otherwise (docs/map-format.md)")->required();
  cmd->add_flag("--write-uncertified", args->write_uncertified, "write --out even when the certificate fails");
  cmd->add_flag("--json", args->json, "print one JSON object");
  cmd->callback([&run, args] { run = [args] { return run_map(*args); }; });
}

}  // namespace ism::cli
