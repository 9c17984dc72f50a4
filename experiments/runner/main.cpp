// ism_experiments MANIFEST --out DIR [--json] [--shared DIR] [--only NAME | --assemble
// DIR] [--list]: for every mesh pair of the
// manifest, build a map (algorithms/pipeline/map_pipeline.h), certify it exactly, measure
// its symmetric L2 stretch, and write DIR/results.csv, DIR/results.md (deterministic),
// DIR/results.json (the rows with the build and machine that made them) and
// DIR/timings.csv (per-stage seconds). `--only` runs one pair and `--assemble` builds the
// tables from such runs, byte for byte those of one run (experiments/workflow/Snakefile
// runs one job per pair). See docs/experiments.md.
//
// Exit status: 0 when every pair is certified, 1 when a pair failed or was not
// certified (the run goes on and records it), 2 for an unusable manifest or --out.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>
#include <nlohmann/json.hpp>

#include "algorithms/map/stretch.h"
#include "algorithms/pipeline/map_pipeline.h"
#include "experiments/runner/landmark_error.h"
#include "experiments/runner/manifest.h"
#include "experiments/runner/plots.h"
#include "experiments/runner/provenance.h"
#include "experiments/runner/results.h"
#include "experiments/runner/truth_error.h"
#include "experiments/support/command_line.h"
#include "experiments/support/process_memory.h"
#include "kernel/error.h"
#include "kernel/io/read_file.h"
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
    "truth_mean", "truth_max", "hash_a",  "hash_b", "status",
    // Provenance of the row (options last: its JSON holds commas, quoted in the CSV).
    "file_hash_a", "file_hash_b", "file_hash_features", "file_hash_truth", "options"};

struct PairResult {
  Json row;
  std::vector<std::pair<std::string, double>> seconds;
  bool certified = false;
};

// Thrown from the progress callback once a pair has used its time (--time-limit): the
// pipeline reports progress at every stage, level and tile, so the pair stops at the
// next report and becomes a failed row.
struct TimeLimit : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The last progress line of the running pair, for the watchdog's row (see run()), and
// whether the results are being written (then the watchdog stands down).
std::mutex progress_mutex;
std::string last_progress = "start";
bool results_written = false;

PairResult run_pair(const PairSpec& pair, std::size_t max_cells, double time_limit) {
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
    row["file_hash_truth"] = pair.truth.empty() ? "" : file_hash(pair.truth);
    Stopwatch stage;
    const Mesh mesh_a = read_mesh_to_map(pair.mesh_a);
    const Mesh mesh_b = read_mesh_to_map(pair.mesh_b);
    result.seconds.emplace_back("read", stage.seconds());
    row["genus"] = genus(mesh_a);
    row["faces_a"] = mesh_a.number_of_faces();
    row["faces_b"] = mesh_b.number_of_faces();
    // Read before mapping, so a bad file costs no map.
    GroundTruth truth;
    if (!pair.truth.empty()) truth = read_ground_truth(pair.truth, mesh_a.number_of_vertices(), mesh_b.number_of_vertices());
    MapPipelineOptions options;
    options.method = map_method_from_string(pair.method);
    options.max_cells = max_cells;
    options.relaxation_passes = pair.relaxation_passes;
    options.cross_paths = pair.cross_paths;
    options.metric = pair.conformal ? IsmMetric::conformal : IsmMetric::stretch;
    options.progress = [&pair, &total, time_limit](const std::string& line) {
      std::cerr << "experiments: " << pair.name << ": " << line << "\n";
      {
        const std::lock_guard<std::mutex> lock(progress_mutex);
        last_progress = line;
      }
      if (time_limit > 0 && total.seconds() > time_limit)
        throw TimeLimit("time limit of " + exact_decimal(time_limit) + " s passed (after: " + line + ")");
    };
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
      const MapStretch stretch = map_stretch(map);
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
      if (!pair.truth.empty()) {
        const TruthError e = map_truth_error(map, truth);
        row["truth_mean"] = (e.mean_ab + e.mean_ba) / 2;
        row["truth_max"] = std::max(e.max_ab, e.max_ba);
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

// What a run writes for one pair: its row, its timing rows and whether it certified.
struct Recorded {
  Json row;
  std::vector<std::vector<std::string>> timings;  // name, stage, seconds
  bool certified = false;
};

Recorded record_pair(const PairSpec& pair, std::size_t max_cells, double time_limit) {
  const PairResult result = run_pair(pair, max_cells, time_limit);
  Recorded out{result.row, {}, result.certified};
  for (const auto& [stage, seconds] : result.seconds) out.timings.push_back({pair.name, stage, exact_decimal(seconds)});
  return out;
}

// A pair's row and timings from the folder a run with --only wrote (the workflow's jobs).
Recorded read_recorded(const PairSpec& pair, const std::filesystem::path& dir) {
  const std::string json_path = (dir / "results.json").string(), timings_path = (dir / "timings.csv").string();
  Json record;
  try {
    record = Json::parse(io::read_file(json_path, "results.json"));
  } catch (const Json::exception& e) {
    throw InputError(json_path, std::string("is not a results.json: ") + e.what());
  }
  if (!record.contains("rows") || !record["rows"].is_array() || record["rows"].size() != 1 ||
      record["rows"][0].value("name", Json()) != pair.name)
    throw InputError(json_path, "does not hold exactly the row of pair " + pair.name);
  Recorded out;
  out.row = record["rows"][0];
  out.row.erase("provenance");
  out.certified = out.row.value("certified", Json()) == true;
  std::istringstream lines(io::read_file(timings_path, "timings.csv"));
  std::string line;
  std::getline(lines, line);  // header
  while (std::getline(lines, line)) {
    const std::size_t last = line.rfind(','), middle = last == std::string::npos ? last : line.rfind(',', last - 1);
    if (middle == std::string::npos) throw InputError(timings_path, "has a line that is not name,stage,seconds");
    out.timings.push_back({line.substr(0, middle), line.substr(middle + 1, last - middle - 1), line.substr(last + 1)});
  }
  return out;
}

int write_results(const std::string& manifest, const std::string& out, std::size_t pairs,
                  const std::vector<Recorded>& recorded, bool json) {
  std::error_code error;
  std::filesystem::create_directories(out, error);
  if (!std::filesystem::is_directory(out)) throw InputError(out, "cannot create the output folder");
  Table table{columns, {}};
  Table timings{{"name", "stage", "seconds"}, {}};
  Json rows = Json::array();
  std::size_t certified = 0;
  for (const Recorded& r : recorded) {
    std::vector<std::string> cells;
    for (const std::string& column : columns) cells.push_back(cell(r.row.value(column, Json())));
    table.rows.push_back(std::move(cells));
    timings.rows.insert(timings.rows.end(), r.timings.begin(), r.timings.end());
    certified += r.certified;
    rows.push_back(r.row);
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
    j["pairs"] = pairs;
    j["certified"] = certified;
    j["results"] = {(dir / "results.csv").string(), (dir / "results.md").string(), (dir / "results.json").string()};
    j["timings"] = (dir / "timings.csv").string();
    j["rows"] = rows;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << certified << " of " << pairs << " pairs certified; wrote " << (dir / "results.csv").string()
              << ", results.md, results.json and timings.csv\n";
  }
  return certified == pairs ? 0 : 1;
}

struct RunOptions {
  std::string manifest, out, shared, only, assemble;
  bool json = false, list = false, plots = true;
  std::size_t max_cells = MapPipelineOptions().max_cells;
  double time_limit = 0;  // seconds per pair, 0: none
};

int run(const RunOptions& o) {
  std::vector<PairSpec> pairs = read_manifest(o.manifest, o.shared);
  if (o.list) {
    for (const PairSpec& pair : pairs) std::cout << pair.name << "\n";
    return 0;
  }
  if (!o.only.empty()) {
    const auto it = std::find_if(pairs.begin(), pairs.end(), [&](const PairSpec& p) { return p.name == o.only; });
    if (it == pairs.end()) throw InputError(o.manifest, "has no pair named " + o.only);
    pairs = {*it};
  }
  // One pair per process (--only, the workflow's jobs): the time limit is exact. A
  // watchdog writes the pair's row as failed and ends the process, since one level of
  // ISM's optimization can outlast the next progress report by many minutes.
  if (!o.only.empty() && o.assemble.empty() && o.time_limit > 0) {
    std::thread([o, pair = pairs[0]] {
      std::this_thread::sleep_for(std::chrono::duration<double>(o.time_limit));
      const std::lock_guard<std::mutex> lock(progress_mutex);
      if (results_written) return;
      Recorded r;
      for (const std::string& column : columns) r.row[column] = nullptr;
      r.row["name"] = pair.name;
      r.row["method"] = pair.method;
      r.row["status"] = "failed: time limit of " + exact_decimal(o.time_limit) + " s passed (after: " + last_progress + ")";
      r.timings.push_back({pair.name, "total", exact_decimal(o.time_limit)});
      try {
        write_results(o.manifest, o.out, 1, {r}, o.json);
      } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        std::_Exit(2);
      }
      std::cerr << "experiments: " << pair.name << ": " << r.row["status"].get<std::string>() << "\n";
      std::_Exit(1);
    }).detach();
  }
  std::vector<Recorded> recorded;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const PairSpec& pair = pairs[i];
    if (!o.assemble.empty()) {
      recorded.push_back(read_recorded(pair, std::filesystem::path(o.assemble) / pair.name));
      continue;
    }
    std::cerr << "experiments: [" << i + 1 << "/" << pairs.size() << "] " << pair.name << " (" << pair.method
              << ", line " << pair.line << ")\n";
    recorded.push_back(record_pair(pair, o.max_cells, o.time_limit));
    std::cerr << "experiments: " << pair.name << ": " << recorded.back().row["status"].get<std::string>() << "\n";
  }
  {
    const std::lock_guard<std::mutex> lock(progress_mutex);
    results_written = true;
  }
  const int status = write_results(o.manifest, o.out, pairs.size(), recorded, o.json);
  // One pair's job in a workflow draws nothing: its table is assembled later.
  if (o.plots && o.only.empty()) draw_plots(o.out);
  return status;
}

}  // namespace
}  // namespace ism::experiments

int main(int argc, char** argv) {
  ism::experiments::configure_process_memory();
  CLI::App app{"ism_experiments: build, certify and measure maps for every pair of a manifest"};
  ism::experiments::RunOptions o;
  o.shared = ISM_SHARED_DIR;
  app.add_option("MANIFEST", o.manifest, "pairs, one per line (docs/experiments.md)")->required();
  app.add_option("--out", o.out, "folder for results.csv, results.md, results.json and timings.csv (required unless --list)");
  app.add_option("--shared", o.shared, "the shared data folder that 'shared:' paths name")->capture_default_str();
  app.add_flag("--json", o.json, "print the rows as one JSON object");
  app.add_flag("!--no-plots", o.plots, "do not draw DIR/plots/*.png (drawn when python3 with matplotlib is installed)");
  app.add_option("--max-cells", o.max_cells, "refuse a map whose tile overlays exceed this many cells (kanai and ism): a failed row, not a long wait")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--time-limit", o.time_limit,
                 "seconds per pair (0: none); a pair past it stops at its next progress report as a failed row. "
                 "Such rows depend on the machine's speed")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--list", o.list, "print the names of the manifest's pairs, one per line, and stop");
  auto* only = app.add_option("--only", o.only, "run only the pair of this name (one job of a workflow)");
  app.add_option("--assemble", o.assemble,
                 "run nothing: build the tables from DIR/NAME/results.json and timings.csv that runs with --only "
                 "wrote for every pair, in manifest order (experiments/workflow/Snakefile)")
      ->excludes(only);
  const std::optional<int> stop = ism::experiments::parse_command_line(app, argc, argv, "ism_experiments", [&] {
    if (!o.list && o.out.empty()) throw CLI::RequiredError("--out");
  });
  if (stop) return *stop;
  return ism::experiments::run_reporting_errors([&] { return ism::experiments::run(o); });
}
