// `ism morph M.ismap --t 0.5 --out frame.obj` or `--frames N --out-dir D`: linear
// vertex paths over Kanai's interpolation mesh (algorithms/morph/morph.h). t = 0 is A's
// shape (every vertex of A present with its own coordinates, every other vertex the
// exact point of A's surface rounded once), t = 1 is B's.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "algorithms/morph/morph.h"
#include "experiments/cli/certificate_json.h"
#include "experiments/cli/commands.h"
#include "experiments/cli/count_option.h"
#include "experiments/cli/output_guard.h"
#include "kernel/error.h"
#include "kernel/io/map_file.h"
#include "kernel/io/write_mesh.h"

namespace ism::cli {
namespace {

struct MorphArgs {
  std::string map, out, out_dir;
  double t = 0.5;
  int frames = 0;
  bool json = false;
};


int run_morph(const MorphArgs& args, bool t_given) {
  const auto start = std::chrono::steady_clock::now();
  if (args.frames > 0 && t_given) throw InputError(args.map, "--t and --frames exclude each other");
  if (args.frames == 0 && args.out.empty()) throw InputError(args.map, "--out is required with --t");
  if (args.frames > 0 && args.out_dir.empty()) throw InputError(args.map, "--out-dir is required with --frames");
  if (!(args.t >= 0.0 && args.t <= 1.0)) throw InputError(args.map, "--t must lie in [0, 1]");
  if (args.frames > 0 && !args.out.empty()) throw InputError(args.out, "--out is for --t; --frames writes into --out-dir");
  if (args.frames == 0 && !args.out_dir.empty()) throw InputError(args.out_dir, "--out-dir is for --frames");
  const InterSurfaceMap map = read_map(args.map);
  if (!certified_for_use(map, args.map)) return 1;
  std::cerr << "morph: " << map.nodes.size() << " vertices, " << map.cell_count() << " cells\n";
  const MorphMesh morph = morph_mesh(map);
  nlohmann::ordered_json outputs = nlohmann::ordered_json::array();
  const auto write_frame = [&](double t, const std::string& path) {
    refuse_overwriting(path, {args.map});
    std::ostringstream header;
    header << "ism morph of " << args.map << " at t = " << exact_decimal(t);
    write_obj(path, morph_frame(morph, t), morph.triangles, {header.str()});
    outputs.push_back(path);
  };
  if (args.frames > 0) {
    std::error_code error;
    std::filesystem::create_directories(args.out_dir, error);
    if (error || !std::filesystem::is_directory(args.out_dir))
      throw InputError(args.out_dir, "cannot be created as a folder" + (error ? ": " + error.message() : std::string()));
    // At least two digits, so frame_00 ... sort and the docs' names hold for any N.
    const int digits = std::max<int>(2, static_cast<int>(std::to_string(args.frames - 1).size()));
    for (int k = 0; k < args.frames; ++k) {
      // k / (N - 1), so the first and last frames are exactly t = 0 and t = 1.
      const double t = args.frames == 1 ? 0.0 : static_cast<double>(k) / (args.frames - 1);
      std::ostringstream name;
      name << "frame_" << std::setw(digits) << std::setfill('0') << k << ".obj";
      write_frame(t, (std::filesystem::path(args.out_dir) / name.str()).string());
      std::cerr << "\rmorph: frame " << k + 1 << "/" << args.frames << std::flush;
    }
    std::cerr << "\n";
  } else {
    write_frame(args.t, args.out);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (args.json) {
    nlohmann::ordered_json j;
    j["vertices"] = morph.on_a.size();
    j["triangles"] = morph.triangles.size();
    j["outputs"] = outputs;
    j["seconds"] = seconds;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "wrote " << outputs.size() << " frame" << (outputs.size() == 1 ? "" : "s") << ": "
              << (args.frames > 0 ? args.out_dir : args.out) << "\n";
  }
  return 0;
}

}  // namespace

void add_morph_command(CLI::App& app, Action& run) {
  auto args = std::make_shared<MorphArgs>();
  CLI::App* cmd = app.add_subcommand("morph", "write morph frames of a map (linear vertex paths)");
  cmd->add_option("MAP", args->map, "map file (.ismap) from `ism map`")->required();
  CLI::Option* t = cmd->add_option("--t", args->t, "time in [0, 1]: 0 is A's shape, 1 is B's")->capture_default_str();
  cmd->add_option("--out", args->out, "the frame at --t, as OBJ");
  cmd->add_option("--frames", args->frames, "write N frames at t = k / (N - 1) instead")->check(positive_count(1'000'000));
  cmd->add_option("--out-dir", args->out_dir, "folder for --frames (frame_00.obj ...)");
  cmd->add_flag("--json", args->json, "print one JSON object");
  cmd->callback([&run, args, t] { run = [args, t] { return run_morph(*args, t->count() > 0); }; });
}

}  // namespace ism::cli
