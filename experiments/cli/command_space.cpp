// `ism space MANIFEST --out DIR` and `ism blend MANIFEST --weights W... --out F.obj`:
// shapes of many meshes on one reference's connectivity (algorithms/morph/shape_space.h).
//
// MANIFEST lists map files, one per line ('#' comments; paths relative to the
// manifest), all from the same reference mesh R (their mesh A, checked by hash) and
// each certified before use. The shapes are R itself, then each map's mesh B resampled
// on R's vertices, in manifest order.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "algorithms/morph/shape_space.h"
#include "experiments/cli/certificate_json.h"
#include "experiments/cli/commands.h"
#include "experiments/cli/json_output.h"
#include "experiments/cli/output_guard.h"
#include "kernel/error.h"
#include "kernel/io/map_file.h"
#include "kernel/io/read_file.h"
#include "kernel/io/text_scanner.h"
#include "kernel/io/write_mesh.h"
#include "kernel/mesh_hash.h"

namespace ism::cli {
namespace {

struct ShapeSet {
  std::vector<std::string> names;  // "reference", then the map files
  std::vector<Shape> shapes;
  std::vector<Triangle> triangles;  // R's
  std::uint64_t reference_hash = 0;
};

// The shapes of every map of the manifest; nothing when a map does not certify (after
// its one-line refusal).
std::optional<ShapeSet> read_shapes(const std::string& manifest) {
  const std::string text = io::read_file(manifest, "manifest");
  io::reject_binary_bytes(text, manifest);
  io::LineScanner lines(text, '#');
  std::string_view line;
  ShapeSet set;
  const std::filesystem::path folder = std::filesystem::path(manifest).parent_path();
  while (lines.next_nonblank(line)) {
    const std::string token(io::next_token(line));
    if (io::has_token(line)) throw InputError(manifest, "one map file per line", lines.where());
    const std::string path = std::filesystem::path(token).is_absolute() ? token : (folder / token).string();
    const InterSurfaceMap map = read_map(path);
    if (!certified_for_use(map, path)) return std::nullopt;
    if (set.shapes.empty()) {
      set.reference_hash = map.mesh_a.hash;
      set.triangles = map.mesh_a.triangles;
      set.names.push_back("reference");
      set.shapes.push_back(reference_shape(map));
    } else if (map.mesh_a.hash != set.reference_hash) {
      throw InputError(path, "its mesh A (" + hash_hex(map.mesh_a.hash) + ") is not the reference of the first map (" +
                                 hash_hex(set.reference_hash) + ")");
    }
    set.names.push_back(path);
    set.shapes.push_back(resampled_shape(map));
    std::cerr << "space: map " << set.shapes.size() - 1 << " read and certified: " << path << "\n";
  }
  if (set.shapes.empty()) throw InputError(manifest, "lists no map file");
  return set;
}

std::vector<Point_3> points_of(const Shape& shape) {
  std::vector<Point_3> points;
  for (std::size_t i = 0; i + 2 < shape.size(); i += 3) points.emplace_back(shape[i], shape[i + 1], shape[i + 2]);
  return points;
}

struct SpaceArgs {
  std::string manifest, out;
  int modes = 3;
  double deviations = 2.0;
  bool json = false;
};

int run_space(const SpaceArgs& args) {
  if (!(args.deviations > 0 && std::isfinite(args.deviations))) throw InputError(args.manifest, "--deviations must be positive");
  std::error_code error;
  std::filesystem::create_directories(args.out, error);
  if (error || !std::filesystem::is_directory(args.out)) throw InputError(args.out, "cannot be created as a folder");
  const std::optional<ShapeSet> set = read_shapes(args.manifest);
  if (!set) return 1;
  const ShapeSpace space = principal_shapes(set->shapes);
  const std::filesystem::path dir(args.out);
  nlohmann::ordered_json outputs = nlohmann::ordered_json::array();
  const auto write = [&](const std::string& name, const Shape& shape, const std::string& what) {
    const std::string path = (dir / name).string();
    refuse_overwriting(path, {args.manifest});
    write_obj(path, points_of(shape), set->triangles, {"ism space of " + args.manifest + ": " + what});
    outputs.push_back(path);
  };
  write("mean.obj", space.mean, "the mean of " + std::to_string(set->shapes.size()) + " shapes");
  double total = 0;
  for (double v : space.variances) total += v;
  nlohmann::ordered_json modes = nlohmann::ordered_json::array();
  for (std::size_t j = 0; j < space.modes.size(); ++j) {
    nlohmann::ordered_json m;
    m["variance"] = space.variances[j];
    m["explained"] = total > 0 ? space.variances[j] / total : 0.0;
    if (static_cast<int>(j) < args.modes) {
      const std::string n = std::to_string(j + 1), d = exact_decimal(args.deviations);
      write("mode_" + n + "_minus.obj", along_mode(space, j, -args.deviations), "mean - " + d + " sd along mode " + n);
      write("mode_" + n + "_plus.obj", along_mode(space, j, args.deviations), "mean + " + d + " sd along mode " + n);
    }
    modes.push_back(m);
  }
  nlohmann::ordered_json j;
  j["shapes"] = set->names;
  j["vertices"] = set->shapes[0].size() / 3;
  j["reference_hash"] = hash_hex(set->reference_hash);
  j["total_variance"] = total;
  j["modes"] = modes;
  j["outputs"] = outputs;
  const std::string summary = (dir / "space.json").string();
  std::ofstream file(summary, std::ios::binary | std::ios::trunc);
  file << j.dump(2) << "\n";
  if (!file.flush()) throw InputError(summary, "write error");
  if (args.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << set->shapes.size() << " shapes, " << space.modes.size() << " modes";
    if (!space.modes.empty())
      std::cout << " (the first explains " << std::fixed << std::setprecision(1)
                << 100 * modes[0]["explained"].get<double>() << " %)";
    std::cout << "; wrote " << summary << " and " << outputs.size() << " shapes\n";
  }
  return 0;
}

struct BlendArgs {
  std::string manifest, out;
  std::vector<double> weights;
  bool json = false;
};

int run_blend(const BlendArgs& args) {
  refuse_overwriting(args.out, {args.manifest});
  require_writable_file(args.out);
  double sum = 0;
  for (double w : args.weights) sum += w;
  // An affine combination keeps the shapes' position and scale; 1e-9 allows weights
  // written in decimal (0.1 + 0.2 + 0.7). Not a topological decision.
  if (!(std::abs(sum - 1.0) <= 1e-9)) throw InputError(args.manifest, "--weights must sum to 1 (they sum to " + exact_decimal(sum) + ")");
  const std::optional<ShapeSet> set = read_shapes(args.manifest);
  if (!set) return 1;
  if (args.weights.size() != set->shapes.size())
    throw InputError(args.manifest, std::to_string(set->shapes.size()) + " shapes (the reference and " +
                                        std::to_string(set->shapes.size() - 1) + " maps) but " +
                                        std::to_string(args.weights.size()) + " weights");
  std::ostringstream header;
  header << "ism blend of " << args.manifest << " with weights";
  for (double w : args.weights) header << " " << exact_decimal(w);
  write_obj(args.out, points_of(blend_shapes(set->shapes, args.weights)), set->triangles, {header.str()});
  report_written(args.json, {{"shapes", set->names}, {"weights", args.weights}}, args.out);
  return 0;
}

}  // namespace

void add_space_command(CLI::App& app, Action& run) {
  auto args = std::make_shared<SpaceArgs>();
  CLI::App* cmd = app.add_subcommand("space", "PCA of the shapes of many maps from one reference mesh");
  cmd->add_option("MANIFEST", args->manifest, "map files from one reference, one per line")->required();
  cmd->add_option("--out", args->out, "folder for mean.obj, mode_K_minus/plus.obj and space.json")->required();
  cmd->add_option("--modes", args->modes, "modes written as shapes")->check(CLI::Range(0, 1000))->capture_default_str();
  cmd->add_option("--deviations", args->deviations, "how many standard deviations along each mode")->capture_default_str();
  cmd->add_flag("--json", args->json, "print space.json");
  cmd->callback([&run, args] { run = [args] { return run_space(*args); }; });
}

void add_blend_command(CLI::App& app, Action& run) {
  auto args = std::make_shared<BlendArgs>();
  CLI::App* cmd = app.add_subcommand("blend", "an affine combination of the shapes of many maps from one reference");
  cmd->add_option("MANIFEST", args->manifest, "map files from one reference, one per line")->required();
  cmd->add_option("--weights", args->weights, "one weight per shape: the reference, then each map; sum 1")->required();
  cmd->add_option("--out", args->out, "the blended shape, as OBJ on the reference's triangles")->required();
  cmd->add_flag("--json", args->json, "print one JSON object");
  cmd->callback([&run, args] { run = [args] { return run_blend(*args); }; });
}

}  // namespace ism::cli
