// ism_stress MESHES --out DIR [--max-faces N] [--copies LIST] [--methods LIST] [--json]:
// the stress suite's inputs (docs/stress.md). For every mesh of the list: the mesh
// (decimated to --max-faces when larger) and its modified copies with their ground
// truth and automatic features, written under DIR, and DIR/stress.manifest with one
// pair per copy and method for ism_experiments (or the Snakemake workflow) to run.
//
// Exit status: 0 when every copy was made, 1 when some were not (each has its reason in
// DIR/copies.csv), 2 for an unusable list or --out.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "algorithms/geodesic/steiner_graph.h"
#include "experiments/runner/manifest.h"
#include "experiments/runner/results.h"
#include "experiments/stress/closest_point_truth.h"
#include "experiments/stress/feature_choice.h"
#include "experiments/stress/stress_copies.h"
#include "experiments/support/command_line.h"
#include "experiments/support/process_memory.h"
#include "kernel/error.h"
#include "kernel/io/read_file.h"
#include "kernel/io/text_scanner.h"
#include "kernel/io/write_mesh.h"
#include "kernel/topology.h"

namespace ism::experiments {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

const std::vector<std::string> all_copies = {"remeshed", "decimated", "noised", "rigid"};

struct ListedMesh {
  std::string name, path, as_listed;  // as_listed (e.g. shared:...) goes into the outputs: no machine's paths
  int line = 0;
};

// `name path` per line, `#` comments; paths as in a manifest (shared:REST allowed).
std::vector<ListedMesh> read_mesh_list(const std::string& path, const std::string& shared) {
  std::istringstream in(io::read_file(path, "mesh list"));
  std::vector<ListedMesh> meshes;
  std::set<std::string> names;
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    const std::vector<std::string> f = io::line_words(text);
    if (f.empty()) continue;
    const std::string where = at_line(line);
    if (f.size() != 2) throw InputError(path, "want 'name mesh'", where);
    // Files are NAME.obj and NAME-COPY.obj: a '-' could make two of them one.
    if (f[0].find_first_of("/\\-") != std::string::npos) throw InputError(path, "a name may not hold '/', '\\' or '-'", where);
    if (!names.insert(f[0]).second) throw InputError(path, "the name '" + f[0] + "' is used twice", where);
    const std::string resolved = resolve_listed_file(f[1], path, shared);
    if (resolved.empty()) throw InputError(path, "no such file: " + f[1], where);
    meshes.push_back({f[0], resolved, f[1], line});
  }
  if (meshes.empty()) throw InputError(path, "no meshes");
  return meshes;
}

// Writes the mesh and reads it back as a map input, so everything downstream sees the
// mesh exactly as ism_experiments will.
Mesh write_and_read(const Mesh& mesh, const std::string& path, const std::vector<std::string>& header) {
  write_obj(path, mesh_points(mesh), mesh_triangles(mesh), header);
  return read_mesh_to_map(path);
}

Mesh make_copy(const std::string& kind, const Mesh& a) {
  if (kind == "remeshed") return isotropically_remeshed(a, remeshing_edge_length(a));
  if (kind == "decimated") return decimated(a, a.number_of_edges() / 2);
  if (kind == "noised") return noised(a, 0.2 * mean_edge_length(a), 1);
  return rigidly_moved(a);
}

struct Options {
  std::string list, out, shared;
  std::size_t max_faces = 2000;
  std::vector<std::string> copies = all_copies, methods = {"kanai", "ism"};
  bool json = false;
};

int run(const Options& o) {
  const std::vector<ListedMesh> meshes = read_mesh_list(o.list, o.shared);
  const fs::path dir(o.out);
  std::error_code error;
  for (const char* sub : {"meshes", "truth", "features"}) fs::create_directories(dir / sub, error);
  if (!fs::is_directory(dir / "features")) throw InputError(o.out, "cannot create the output folder");
  Table table{{"name", "copy", "source", "genus_a", "genus_b", "faces_a", "faces_b", "features", "status"}, {}};
  std::ostringstream manifest;
  manifest << "# ism_stress: " << meshes.size() << " meshes, --max-faces " << o.max_faces
           << " (docs/stress.md; run it with ism_experiments --max-cells 1000000)\n"
           << "#   name method mesh_a mesh_b features FILE truth FILE\n";
  std::size_t made = 0, wanted = 0;
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    const ListedMesh& m = meshes[i];
    std::cerr << "stress: [" << i + 1 << "/" << meshes.size() << "] " << m.name << "\n";
    Mesh a;
    std::string a_status;
    try {
      a = read_mesh_to_map(m.path);
      if (o.max_faces > 0 && a.number_of_faces() > o.max_faces) a = decimated(a, 3 * o.max_faces / 2);
      a = write_and_read(a, (dir / "meshes" / (m.name + ".obj")).string(),
                         {"ism_stress: " + m.as_listed + (o.max_faces > 0 ? ", at most about " + std::to_string(o.max_faces) + " faces" : "")});
    } catch (const std::exception& e) {
      a_status = std::string("failed: ") + e.what();
    }
    for (const std::string& kind : o.copies) {
      ++wanted;
      const std::string copy = m.name + "-" + kind;
      std::vector<std::string> row = {m.name, kind, m.as_listed, "", "", "", "", "", a_status};
      if (a_status.empty()) try {
          row[3] = std::to_string(genus(a));
          row[5] = std::to_string(a.number_of_faces());
          const std::string b_file = "meshes/" + copy + ".obj";
          const Mesh b = write_and_read(make_copy(kind, a), (dir / b_file).string(), {"ism_stress: " + kind + " copy of " + m.name});
          row[4] = std::to_string(genus(b));
          row[6] = std::to_string(b.number_of_faces());
          const bool same_vertices = kind == "noised" || kind == "rigid";
          const GroundTruth truth = same_vertices ? same_vertex_truth(a, b) : closest_point_truth(a, b);
          const std::string truth_file = "truth/" + copy + ".truth", features_file = "features/" + copy + ".pairs";
          write_ground_truth((dir / truth_file).string(), truth,
                             {"ism_stress: true partners, " + std::string(same_vertices ? "vertex i <-> vertex i" : "closest points")});
          const FeaturePairs features = stress_features(a, b, truth);
          std::ostringstream pairs;
          pairs << "# ism_stress: " << features.size() << " features, farthest-point order on A (docs/stress.md)\n";
          for (const auto& [ia, ib] : features) pairs << ia << " " << ib << "\n";
          write_text((dir / features_file).string(), pairs.str());
          row[7] = std::to_string(features.size());
          for (const std::string& method : o.methods)
            manifest << copy << "-" << method << " " << method << " meshes/" << m.name << ".obj " << b_file << " features "
                     << features_file << " truth " << truth_file << "\n";
          row[8] = "ok";
          ++made;
        } catch (const std::exception& e) {
          row[8] = std::string("failed: ") + e.what();
        }
      std::cerr << "stress: " << copy << ": " << row[8] << "\n";
      table.rows.push_back(std::move(row));
    }
  }
  write_text((dir / "stress.manifest").string(), manifest.str());
  write_text((dir / "copies.csv").string(), to_csv(table));
  write_text((dir / "copies.md").string(), to_markdown(table));
  if (o.json) {
    Json j;
    j["meshes"] = meshes.size();
    j["copies"] = wanted;
    j["made"] = made;
    j["manifest"] = (dir / "stress.manifest").string();
    j["rows"] = Json::array();
    for (const auto& row : table.rows) {
      Json r;
      for (std::size_t k = 0; k < row.size(); ++k) r[table.header[k]] = row[k];
      j["rows"].push_back(r);
    }
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << made << " of " << wanted << " copies made; wrote " << (dir / "stress.manifest").string() << " and copies.csv\n";
  }
  return made == wanted ? 0 : 1;
}

}  // namespace
}  // namespace ism::experiments

int main(int argc, char** argv) {
  ism::experiments::configure_process_memory();
  CLI::App app{"ism_stress: modified copies of meshes with ground truth, and a manifest that maps each to its original"};
  ism::experiments::Options o;
  o.shared = ISM_SHARED_DIR;
  app.add_option("MESHES", o.list, "'name mesh' per line (experiments/stress/meshes.list)")->required();
  app.add_option("--out", o.out, "folder for meshes/, truth/, features/, stress.manifest and copies.csv")->required();
  app.add_option("--shared", o.shared, "the shared data folder that 'shared:' paths name")->capture_default_str();
  app.add_option("--max-faces", o.max_faces, "decimate larger meshes to about this many faces first (0: never)")
      ->capture_default_str();
  app.add_option("--copies", o.copies, "which copies, comma separated")
      ->delimiter(',')
      ->check(CLI::IsMember(ism::experiments::all_copies))
      ->capture_default_str();
  app.add_option("--methods", o.methods, "methods to list in the manifest, comma separated")
      ->delimiter(',')
      ->check(CLI::IsMember({"kanai", "ism"}))
      ->capture_default_str();
  app.add_flag("--json", o.json, "print the copies as one JSON object");
  const std::optional<int> stop = ism::experiments::parse_command_line(app, argc, argv, "ism_stress", [&] {
    // Each copy and method once: a repeat would name two manifest pairs alike.
    for (auto* list : {&o.copies, &o.methods}) {
      std::vector<std::string> once;
      for (const std::string& x : *list)
        if (std::find(once.begin(), once.end(), x) == once.end()) once.push_back(x);
      *list = std::move(once);
    }
  });
  if (stop) return *stop;
  return ism::experiments::run_reporting_errors([&] { return ism::experiments::run(o); });
}
