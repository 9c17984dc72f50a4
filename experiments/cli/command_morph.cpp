// `ism morph M.ismap --t 0.5 --out frame.obj` or `--frames N --out-dir D`, with
// `--paths linear|polar|arap|laplacian [--schedule F]` (algorithms/morph/vertex_paths.h) over Kanai's
// interpolation mesh (algorithms/morph/morph.h). t = 0 is A's shape (every vertex of A
// present with its own coordinates, every other vertex the exact point of A's surface
// rounded once), t = 1 is B's, whatever the path. With --json each frame is measured
// (area, volume, self-intersecting triangle pairs) beside the linear path's frame.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "algorithms/morph/frame_measures.h"
#include "algorithms/morph/laplacian_path.h"
#include "algorithms/morph/morph.h"
#include "algorithms/morph/vertex_paths.h"
#include "experiments/cli/certificate_json.h"
#include "experiments/cli/commands.h"
#include "experiments/cli/count_option.h"
#include "experiments/cli/output_guard.h"
#include "experiments/cli/value_rows.h"
#include "kernel/error.h"
#include "kernel/io/map_file.h"
#include "kernel/io/write_gltf_morph.h"
#include "kernel/io/write_mesh.h"

namespace ism::cli {
namespace {

struct MorphArgs {
  std::string map, out, out_dir, paths = "linear", gltf, schedule;
  std::vector<Index> schedule_from;
  double t = 0.5, duration = 2.0, window = 0.5;
  int frames = 0;
  bool json = false;
};


// A schedule file: one row `start end` per vertex of A (0 <= start <= end <= 1).
TransitionTimes read_schedule(const std::string& path, const InterSurfaceMap& map) {
  std::size_t stride = 2;
  const std::vector<double> rows = read_value_rows(path, map.mesh_a.points.size(), stride, "mesh A of the map");
  std::vector<double> start, end;
  for (std::size_t v = 0; v < map.mesh_a.points.size(); ++v) {
    start.push_back(rows[2 * v]);
    end.push_back(rows[2 * v + 1]);
    if (!(0.0 <= start.back() && start.back() <= end.back() && end.back() <= 1.0))
      throw InputError(path, "vertex " + std::to_string(v) + " needs 0 <= start <= end <= 1",
                       "row " + std::to_string(v + 1));
  }
  return times_from_mesh_a(map, start, end);
}

nlohmann::ordered_json measures_json(const FrameMeasures& m) {
  nlohmann::ordered_json j;
  j["area"] = m.area;
  if (m.closed) j["volume"] = m.volume;
  j["self_intersections"] = m.self_intersections;
  j["degenerate_triangles"] = m.degenerate_triangles;
  return j;
}

// A frame's measures and, beside them, the linear path's frame at the same t and the
// relative change of volume (closed shapes) or area against it.
nlohmann::ordered_json frame_json(const MorphMesh& morph, const std::vector<Point_3>& frame, double t,
                                  VertexPathKind kind) {
  const FrameMeasures here = measure_frame(frame, morph.triangles, true);
  nlohmann::ordered_json j;
  j["t"] = t;
  j["measures"] = measures_json(here);
  if (kind != VertexPathKind::linear) {
    const FrameMeasures linear = measure_frame(morph_frame(morph, t), morph.triangles, true);
    j["linear"] = measures_json(linear);
    const double mine = here.closed ? here.volume : here.area, theirs = here.closed ? linear.volume : linear.area;
    j[here.closed ? "volume_change_vs_linear" : "area_change_vs_linear"] =
        theirs != 0 ? (mine - theirs) / std::abs(theirs) : 0.0;
  }
  return j;
}

int run_morph(const MorphArgs& args, bool t_given) {
  const auto start = std::chrono::steady_clock::now();
  if (args.frames > 0 && t_given) throw InputError(args.map, "--t and --frames exclude each other");
  if (!args.gltf.empty() && args.frames < 2) throw InputError(args.gltf, "--gltf needs --frames N with N >= 2");
  if (args.frames == 0 && args.out.empty()) throw InputError(args.map, "--out is required with --t");
  if (args.frames > 0 && args.out_dir.empty() && args.gltf.empty())
    throw InputError(args.map, "--frames needs --out-dir, --gltf or both");
  if (!(args.duration > 0.0 && std::isfinite(args.duration))) throw InputError(args.map, "--duration must be positive");
  if (!(args.t >= 0.0 && args.t <= 1.0)) throw InputError(args.map, "--t must lie in [0, 1]");
  if (args.frames > 0 && !args.out.empty()) throw InputError(args.out, "--out is for --t; --frames writes into --out-dir");
  if (args.frames == 0 && !args.out_dir.empty()) throw InputError(args.out_dir, "--out-dir is for --frames");
  const VertexPathKind kind = *parse_vertex_path(args.paths);  // CLI11 checked the name
  if ((!args.schedule.empty() || !args.schedule_from.empty()) && kind != VertexPathKind::laplacian)
    throw InputError(args.map, "--schedule and --schedule-from are for --paths laplacian");
  if (!args.schedule.empty() && !args.schedule_from.empty())
    throw InputError(args.schedule, "--schedule and --schedule-from exclude each other");
  if (!(args.window > 0.0 && args.window <= 1.0)) throw InputError(args.map, "--window must lie in (0, 1]");
  if (!args.gltf.empty()) {
    refuse_overwriting(args.gltf, {args.map});
    require_writable_file(args.gltf);
  }
  const InterSurfaceMap map = read_map(args.map);
  if (!certified_for_use(map, args.map)) return 1;
  std::cerr << "morph: " << map.nodes.size() << " vertices, " << map.cell_count() << " cells, " << args.paths
            << " paths\n";
  const MorphMesh morph = morph_mesh(map);
  const auto prepare_start = std::chrono::steady_clock::now();
  std::unique_ptr<VertexPaths> paths;
  if (!args.schedule.empty()) {
    paths = make_laplacian_paths(morph, read_schedule(args.schedule, map));
  } else if (!args.schedule_from.empty()) {
    for (Index v : args.schedule_from)
      if (v >= map.mesh_a.points.size())
        throw InputError(args.map, "--schedule-from vertex " + std::to_string(v) + " is not a vertex of A (it has " +
                                       std::to_string(map.mesh_a.points.size()) + ")");
    const auto [start, end] = schedule_grown_from(map.mesh_a, args.schedule_from, args.window);
    paths = make_laplacian_paths(morph, times_from_mesh_a(map, start, end));
  } else {
    paths = make_vertex_paths(morph, kind);
  }
  const double prepare_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - prepare_start).count();
  nlohmann::ordered_json outputs = nlohmann::ordered_json::array(), frames = nlohmann::ordered_json::array();
  std::vector<std::vector<Point_3>> gltf_frames;
  std::vector<double> gltf_times;
  // Writes the frame at t as OBJ to `path` (none when empty) and keeps it for --gltf.
  const auto make_frame = [&](double t, const std::string& path) {
    const std::vector<Point_3> frame = paths->frame(t);
    if (!path.empty()) {
      refuse_overwriting(path, {args.map});
      std::ostringstream header;
      header << "ism morph of " << args.map << " at t = " << exact_decimal(t) << ", " << args.paths << " paths";
      write_obj(path, frame, morph.triangles, {header.str()});
      outputs.push_back(path);
    }
    if (args.json) frames.push_back(frame_json(morph, frame, t, kind));
    if (!args.gltf.empty()) {
      gltf_frames.push_back(frame);
      gltf_times.push_back(t * args.duration);
    }
  };
  if (args.frames > 0) {
    if (!args.out_dir.empty()) {
      std::error_code error;
      std::filesystem::create_directories(args.out_dir, error);
      if (error || !std::filesystem::is_directory(args.out_dir))
        throw InputError(args.out_dir,
                         "cannot be created as a folder" + (error ? ": " + error.message() : std::string()));
    }
    // At least two digits, so frame_00 ... sort and the docs' names hold for any N.
    const int digits = std::max<int>(2, static_cast<int>(std::to_string(args.frames - 1).size()));
    for (int k = 0; k < args.frames; ++k) {
      // k / (N - 1), so the first and last frames are exactly t = 0 and t = 1.
      const double t = args.frames == 1 ? 0.0 : static_cast<double>(k) / (args.frames - 1);
      std::ostringstream name;
      name << "frame_" << std::setw(digits) << std::setfill('0') << k << ".obj";
      make_frame(t, args.out_dir.empty() ? std::string() : (std::filesystem::path(args.out_dir) / name.str()).string());
      std::cerr << "\rmorph: frame " << k + 1 << "/" << args.frames << std::flush;
    }
    std::cerr << "\n";
    if (!args.gltf.empty()) {
      write_gltf_morph(args.gltf, gltf_frames, morph.triangles, gltf_times,
                       "ism morph (" + args.paths + " paths) of " + args.map);
      outputs.push_back(args.gltf);
    }
  } else {
    make_frame(args.t, args.out);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (args.json) {
    nlohmann::ordered_json j;
    j["paths"] = args.paths;
    j["vertices"] = morph.on_a.size();
    j["triangles"] = morph.triangles.size();
    j["outputs"] = outputs;
    j["frames"] = frames;
    j["prepare_seconds"] = prepare_seconds;
    j["seconds"] = seconds;
    std::cout << j.dump(2) << "\n";
  } else {
    if (!args.out_dir.empty() || !args.out.empty())
      std::cout << "wrote " << (args.frames > 0 ? args.frames : 1) << " frame" << (args.frames > 1 ? "s" : "") << ": "
                << (args.frames > 0 ? args.out_dir : args.out) << "\n";
    if (!args.gltf.empty()) std::cout << "wrote the animated morph (" << args.frames << " frames): " << args.gltf << "\n";
  }
  return 0;
}

}  // namespace

void add_morph_command(CLI::App& app, Action& run) {
  auto args = std::make_shared<MorphArgs>();
  CLI::App* cmd = app.add_subcommand("morph", "write morph frames of a map (linear, polar, as-rigid-as-possible or Laplacian paths)");
  cmd->add_option("MAP", args->map, "map file (.ismap or .ismapb) from `ism map`")->required();
  CLI::Option* t = cmd->add_option("--t", args->t, "time in [0, 1]: 0 is A's shape, 1 is B's")->capture_default_str();
  cmd->add_option("--out", args->out, "the frame at --t, as OBJ");
  cmd->add_option("--frames", args->frames, "write N frames at t = k / (N - 1) instead")->check(positive_count(1'000'000));
  cmd->add_option("--out-dir", args->out_dir, "folder for --frames (frame_00.obj ...)");
  cmd->add_option("--gltf", args->gltf,
                  "with --frames: also write all frames as one glTF 2.0 binary file (.glb) with morph targets and "
                  "an animation, for Blender or a web viewer");
  cmd->add_option("--duration", args->duration, "seconds the --gltf animation takes from A to B")
      ->capture_default_str();
  cmd->add_option("--paths", args->paths,
                  "vertex paths: linear ((1 - t) a + t b), polar (global rotation and stretch interpolated, "
                  "then the linear residual), arap (as-rigid-as-possible, per triangle) or laplacian "
                  "(Laplacian coordinates on per-vertex schedules, --schedule)")
      ->check(CLI::IsMember({"linear", "polar", "arap", "laplacian"}))
      ->capture_default_str();
  cmd->add_option("--schedule", args->schedule,
                  "with --paths laplacian: one row 'start end' per vertex of A (times in [0, 1]) when each part "
                  "changes; without it every vertex changes from 0 to 1 (the linear path)");
  cmd->add_option("--schedule-from", args->schedule_from,
                  "with --paths laplacian: vertices of A the change grows from, over the surface (instead of "
                  "--schedule)");
  cmd->add_option("--window", args->window, "with --schedule-from: the time each vertex takes to change, in (0, 1]")
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "print one JSON object, with each frame measured against the linear path");
  cmd->callback([&run, args, t] { run = [args, t] { return run_morph(*args, t->count() > 0); }; });
}

}  // namespace ism::cli
