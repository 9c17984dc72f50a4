// ism_experiments MANIFEST --out DIR [--json] [--shared DIR]: for every mesh pair of the
// manifest, build a map (algorithms/pipeline/map_pipeline.h), certify it exactly, measure
// its symmetric L2 stretch, and write DIR/results.csv, DIR/results.md (deterministic),
// DIR/results.json (the rows with the build and machine that made them) and
// DIR/timings.csv (per-stage seconds). See docs/experiments.md.
//
// Exit status: 0 when every pair is certified, 1 when a pair failed or was not
// certified (the run goes on and records it), 2 for an unusable manifest or --out.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "algorithms/map/stretch.h"
#include "algorithms/morph/morph.h"
#include "algorithms/pipeline/map_pipeline.h"
#include "experiments/runner/landmark_error.h"
#include "experiments/runner/manifest.h"
#include "experiments/runner/provenance.h"
#include "experiments/runner/results.h"
#include "kernel/error.h"
#include "kernel/io/write_mesh.h"
#include "kernel/mesh_hash.h"
#include "kernel/stopwatch.h"
#include "kernel/topology.h"

namespace ism::experiments {
namespace {

using Json = nlohmann::ordered_json;

const std::vector<std::string> columns = {
    "name",      "method",        "genus",     "faces_a",           "faces_b",        "features",
    "inserted_features", "patches", "nodes",   "cells",             "crossings",      "certified",
    "failed_check", "stretch_symmetric", "stretch_a_to_b", "stretch_b_to_a", "landmarks_given",
    "heldout_mean_ab", "heldout_max_ab", "heldout_mean_ba", "heldout_max_ba", "nearest_mean", "nearest_max",
    "hash_a",  "hash_b", "status",
    // Provenance of the row (options last: its JSON holds commas, quoted in the CSV).
    "file_hash_a", "file_hash_b", "file_hash_features", "options"};

struct PairResult {
  Json row;
  std::vector<std::pair<std::string, double>> seconds;
  bool certified = false;
};

PairResult run_pair(const PairSpec& pair) {
  PairResult result;
  Json& row = result.row;
  for (const std::string& column : columns) row[column] = nullptr;
  row["name"] = pair.name;
  row["method"] = pair.method;
  const Stopwatch total;
  try {
    row["file_hash_a"] = file_hash(pair.mesh_a);
    row["file_hash_b"] = file_hash(pair.mesh_b);
    // One fingerprint for the correspondence, whichever form it came in.
    row["file_hash_features"] = !pair.features.empty()     ? file_hash(pair.features)
                                : !pair.landmarks_a.empty() ? file_hash(pair.landmarks_a) + "+" + file_hash(pair.landmarks_b)
                                                            : "";
    Stopwatch stage;
    const Mesh mesh_a = read_mesh_to_map(pair.mesh_a);
    const Mesh mesh_b = read_mesh_to_map(pair.mesh_b);
    result.seconds.emplace_back("read", stage.seconds());
    row["genus"] = genus(mesh_a);
    row["faces_a"] = mesh_a.number_of_faces();
    row["faces_b"] = mesh_b.number_of_faces();
    MapPipelineOptions options;
    options.method = map_method_from_string(pair.method);
    options.progress = [&pair](const std::string& line) { std::cerr << "experiments: " << pair.name << ": " << line << "\n"; };
    FeaturePairs features;
    if (options.method != MapMethod::sphere)
      features = read_feature_correspondence({pair.features, pair.landmarks_a, pair.landmarks_b}, mesh_a, pair.mesh_a,
                                             mesh_b, pair.mesh_b);
    FeaturePairs held_out;
    if (pair.given_landmarks > 0) {
      GivenAndHeldOut split = split_landmarks(features, mesh_a, pair.given_landmarks);
      features = std::move(split.given);
      held_out = std::move(split.held_out);
      row["landmarks_given"] = features.size();
    }
    MapPipelineResult build;
    try {
      build = compute_map(mesh_a, mesh_b, features, options);
    } catch (const MapPipelineError& e) {
      throw describe_failure(e, pair.mesh_a, pair.mesh_b);
    }
    result.seconds.insert(result.seconds.end(), build.seconds.begin(), build.seconds.end());
    const InterSurfaceMap& map = build.map;
    row["features"] = build.features;
    row["inserted_features"] = build.inserted_features;
    row["patches"] = map.has_partition ? map.partition.patches : 0;
    row["nodes"] = map.nodes.size();
    row["cells"] = map.cell_count();
    row["crossings"] = build.crossings;
    row["options"] = map.options_json;
    row["hash_a"] = hash_hex(map.mesh_a.hash);
    row["hash_b"] = hash_hex(map.mesh_b.hash);
    const MapCertificate& certificate = build.certificate;
    result.certified = certificate.valid;
    row["certified"] = certificate.valid;
    if (certificate.valid) {
      stage.restart();
      const MorphMesh morph = morph_mesh(map);
      const MapStretch stretch = map_stretch(morph.on_a, morph.on_b, morph.triangles);
      result.seconds.emplace_back("stretch", stage.seconds());
      row["failed_check"] = "";
      row["stretch_symmetric"] = stretch.symmetric;
      row["stretch_a_to_b"] = stretch.a_to_b;
      row["stretch_b_to_a"] = stretch.b_to_a;
      if (!held_out.empty()) {
        const LandmarkError through_map = map_landmark_error(map, held_out);
        const LandmarkError nearest = nearest_point_error(mesh_a, mesh_b, held_out);
        row["heldout_mean_ab"] = through_map.mean_ab;
        row["heldout_max_ab"] = through_map.max_ab;
        row["heldout_mean_ba"] = through_map.mean_ba;
        row["heldout_max_ba"] = through_map.max_ba;
        row["nearest_mean"] = (nearest.mean_ab + nearest.mean_ba) / 2;
        row["nearest_max"] = std::max(nearest.max_ab, nearest.max_ba);
      }
      row["status"] = "ok";
    } else {
      row["failed_check"] = to_string(certificate.check);
      row["status"] = "not certified: " + certificate.message;
    }
  } catch (const std::exception& e) {  // InputError, PreconditionError, bad_alloc: this pair only
    row["status"] = std::string("failed: ") + e.what();
  }
  result.seconds.emplace_back("total", total.seconds());
  return result;
}

// The table's text of a value: exact_decimal for doubles, empty for null.
std::string cell(const Json& value) {
  if (value.is_null()) return "";
  if (value.is_string()) return value.get<std::string>();
  if (value.is_number_float()) return exact_decimal(value.get<double>());
  return value.dump();  // integers and booleans
}

int run(const std::string& manifest, const std::string& out, const std::string& shared, bool json) {
  const std::vector<PairSpec> pairs = read_manifest(manifest, shared);
  std::error_code error;
  std::filesystem::create_directories(out, error);
  if (!std::filesystem::is_directory(out)) throw InputError(out, "cannot create the output folder");
  Table table{columns, {}};
  Table timings{{"name", "stage", "seconds"}, {}};
  Json rows = Json::array();
  std::size_t certified = 0;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const PairSpec& pair = pairs[i];
    std::cerr << "experiments: [" << i + 1 << "/" << pairs.size() << "] " << pair.name << " (" << pair.method
              << ", line " << pair.line << ")\n";
    const PairResult result = run_pair(pair);
    std::vector<std::string> cells;
    for (const std::string& column : columns) cells.push_back(cell(result.row[column]));
    table.rows.push_back(std::move(cells));
    for (const auto& [stage, seconds] : result.seconds) timings.rows.push_back({pair.name, stage, exact_decimal(seconds)});
    certified += result.certified;
    std::cerr << "experiments: " << pair.name << ": " << result.row["status"].get<std::string>() << "\n";
    rows.push_back(result.row);
  }
  const std::filesystem::path dir(out);
  write_text((dir / "results.csv").string(), to_csv(table));
  write_text((dir / "results.md").string(), to_markdown(table));
  write_text((dir / "timings.csv").string(), to_csv(timings));
  // results.json: the same rows, each with the build and machine that produced it.
  const Json provenance = build_provenance();
  Json record;
  record["manifest"] = manifest;
  record["manifest_hash"] = file_hash(manifest);
  record["provenance"] = provenance;
  record["rows"] = Json::array();
  for (Json row : rows) {
    row["provenance"] = provenance;
    record["rows"].push_back(std::move(row));
  }
  write_text((dir / "results.json").string(), record.dump(2) + "\n");
  if (json) {
    Json j;
    j["manifest"] = manifest;
    j["pairs"] = pairs.size();
    j["certified"] = certified;
    j["results"] = {(dir / "results.csv").string(), (dir / "results.md").string(), (dir / "results.json").string()};
    j["timings"] = (dir / "timings.csv").string();
    j["rows"] = rows;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << certified << " of " << pairs.size() << " pairs certified; wrote " << (dir / "results.csv").string()
              << ", results.md, results.json and timings.csv\n";
  }
  return certified == pairs.size() ? 0 : 1;
}

}  // namespace
}  // namespace ism::experiments

int main(int argc, char** argv) {
  CLI::App app{"ism_experiments: build, certify and measure maps for every pair of a manifest"};
  std::string manifest, out, shared = ISM_SHARED_DIR;
  bool json = false;
  app.add_option("MANIFEST", manifest, "pairs, one per line (docs/experiments.md)")->required();
  app.add_option("--out", out, "folder for results.csv, results.md, results.json and timings.csv")->required();
  app.add_option("--shared", shared, "the shared data folder that 'shared:' paths name")->capture_default_str();
  app.add_flag("--json", json, "print the rows as one JSON object");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "error: " << e.what() << " (see ism_experiments --help)\n";
    return 2;
  }
  try {
    return ism::experiments::run(manifest, out, shared, json);
  } catch (const ism::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}
