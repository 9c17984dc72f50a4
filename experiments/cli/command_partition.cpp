// `ism partition A B ...`: cut two meshes into the same triangular patches along
// corresponding paths between corresponding features, and certify it exactly.
// Exit 0 when certified legal, 1 when not, 2 for unusable input.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "algorithms/pipeline/certified_partition.h"
#include "algorithms/partition/feature_input.h"
#include "experiments/cli/commands.h"
#include "experiments/cli/feature_options.h"
#include "kernel/error.h"
#include "kernel/io/write_mesh.h"
#include "kernel/mesh.h"
#include "validation/partition_certificate.h"

namespace ism::cli {
namespace {

struct PartitionArgs {
  std::string a, b, pcm, validate = "end", out, path_order = "a";
  FeatureFiles features;
  bool json = false;
};

void write_paths(const std::string& path, const MeshPartition& p) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path, "cannot be opened for writing");
  out << "# ism partition path network: " << p.features << " features, " << p.paths.size() << " paths\n";
  for (std::size_t f = 0; f < p.features; ++f) {
    out << "feature " << f << " " << p.side[0].feature_vertex[f] << " " << p.side[1].feature_vertex[f] << "\n";
  }
  for (std::size_t q = 0; q < p.paths.size(); ++q) {
    out << "path " << q << " " << p.paths[q].from << " " << p.paths[q].to << " " << (p.paths[q].on_boundary ? 1 : 0) << "\n";
    for (int s = 0; s < 2; ++s) {
      out << (s == 0 ? "A" : "B");
      for (std::uint32_t v : p.side[s].path_vertices[q]) out << " " << v;
      out << "\n";
    }
  }
  if (!out) throw InputError(path, "write error");
}

int run_partition(const PartitionArgs& args) {
  const auto start = std::chrono::steady_clock::now();
  Mesh a, b;
  try {
    a = read_mesh_to_map(args.a);
  } catch (const PreconditionError& e) {
    throw InputError(args.a, e.what());
  }
  try {
    b = read_mesh_to_map(args.b);
  } catch (const PreconditionError& e) {
    throw InputError(args.b, e.what());
  }
  const FeaturePairs pairs = read_feature_correspondence(args.features, a, args.a, b, args.b);
  std::cerr << "partition: " << args.a << " (" << a.number_of_vertices() << " vertices) and " << args.b << " ("
            << b.number_of_vertices() << " vertices), " << pairs.size() << " features\n";
  CertifiedPartitionOptions options;
  if (!args.pcm.empty()) options.control_faces = read_control_mesh(args.pcm, pairs.size());
  options.order_by_longer_length = args.path_order == "longer";
  options.validate = args.validate == "every-step" ? StepValidation::every_step : StepValidation::end;
  options.progress = [](const std::string& line) { std::cerr << line << "\n"; };
  MeshPartition result;
  try {
    result = certified_partition(a, b, pairs, options);
  } catch (const PreconditionError& e) {
    throw InputError(args.features.pairs.empty() ? args.features.landmarks_b : args.features.pairs, e.what());
  }
  const PartitionCertificate certificate = certify_partition(result, a, b);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const bool legal = result.legal() && certificate.legal;
  if (!args.out.empty()) {
    std::filesystem::create_directories(args.out);
    for (int s = 0; s < 2; ++s) {
      const PartitionSide& side = result.side[s];
      std::vector<Point_3> points(side.refined.points().begin(), side.refined.points().end());
      write_ply(args.out + (s == 0 ? "/a.ply" : "/b.ply"), points, mesh_triangles(side.refined), {{"patch", side.face_patch}},
                {"ism partition of " + (s == 0 ? args.a : args.b), legal ? "certified legal" : "NOT legal: " + certificate.failure});
    }
    write_paths(args.out + "/paths.txt", result);
  }
  if (args.json) {
    nlohmann::ordered_json j;
    j["legal"] = legal;
    j["features"] = result.features;
    j["inserted_features"] = result.inserted_features;
    j["paths"] = result.paths.size();
    j["patches"] = result.patches.size();
    j["failed_check"] = certificate.failed_check;
    j["failure"] = legal ? "" : (result.failure.empty() ? certificate.failure : result.failure);
    const PartitionCounters& c = result.counters;
    j["counters"] = {{"candidates", c.candidates}, {"accepted", c.accepted}, {"retraced_crossing", c.retraced_crossing},
                     {"sector_mismatch", c.sector_mismatch}, {"rejected_no_path_b", c.rejected_no_path_b},
                     {"rejected_cycle_before_tree", c.rejected_cycle_before_tree}, {"rejected_separating", c.rejected_separating},
                     {"rejected_face_shape", c.rejected_face_shape}, {"rejected_self_crossing", c.rejected_self_crossing},
                     {"rejected_double_path", c.rejected_double_path},
                     {"deferred_by_b", c.deferred_by_b},
                     {"validations", c.validations}};
    j["refined_vertices_a"] = result.side[0].refined.number_of_vertices();
    j["refined_vertices_b"] = result.side[1].refined.number_of_vertices();
    j["output"] = args.out.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(args.out);
    j["seconds"] = seconds;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << (legal ? "certified legal" : "NOT legal") << ": " << result.patches.size() << " patches, " << result.paths.size()
              << " paths, " << result.features << " features (" << result.inserted_features << " inserted)\n";
    if (!legal) std::cout << "  failure: " << (result.failure.empty() ? certificate.failure : result.failure) << "\n";
  }
  return legal ? 0 : 1;
}

}  // namespace

void add_partition_command(CLI::App& app, Action& run) {
  CLI::App* cmd = app.add_subcommand("partition", "Cut two meshes of the same topology into the same triangular patches "
                                                  "between corresponding features, certified exactly");
  auto args = std::make_shared<PartitionArgs>();
  cmd->add_option("A", args->a, "first mesh")->required();
  cmd->add_option("B", args->b, "second mesh")->required();
  add_feature_options(*cmd, args->features);
  cmd->add_option("--pcm", args->pcm, "Kanai's partition control mesh: one face per line, feature ids counterclockwise");
  cmd->add_option("--validate", args->validate, "run the certificate at the end or after every accepted path")
      ->capture_default_str()->check(CLI::IsMember({"end", "every-step"}));
  cmd->add_option("--path-order", args->path_order,
                  "candidate paths in increasing length on A (a, the order Kanai's tiles use) or in increasing "
                  "order of the longer of their lengths on A and B, each over the root of its area (longer; "
                  "ism map tries both)")
      ->capture_default_str()->check(CLI::IsMember({"a", "longer"}));
  cmd->add_option("--out", args->out, "folder for a.ply, b.ply (face property 'patch') and paths.txt");
  cmd->add_flag("--json", args->json, "print one JSON object");
  cmd->callback([&run, args] { run = [args] { return run_partition(*args); }; });
}

}  // namespace ism::cli
