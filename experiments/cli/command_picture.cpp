// `ism picture M.ismap --out F.png`: a PNG of a certified map for people without a
// viewer (experiments/picture/map_picture.h): A and B in matching colours through the
// map, and the morph at t = 0, 1/4, 1/2, 3/4, 1. The map is certified first, like
// every command that uses one.
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "experiments/cli/certificate_json.h"
#include "experiments/cli/commands.h"
#include "experiments/cli/count_option.h"
#include "experiments/cli/output_guard.h"
#include "experiments/picture/map_picture.h"
#include "kernel/io/map_file.h"

namespace ism::cli {
namespace {

struct PictureArgs {
  std::string map, out, paths = "arap";
  int panel = 256;
  bool json = false;
};

int run_picture(const PictureArgs& args) {
  const auto start = std::chrono::steady_clock::now();
  refuse_overwriting(args.out, {args.map});
  require_writable_file(args.out);
  const InterSurfaceMap map = read_map(args.map);
  if (!certified_for_use(map, args.map)) return 1;
  std::cerr << "picture: " << map.cell_count() << " cells, morph along " << args.paths << " paths\n";
  const io::RgbImage image = map_picture(map, args.panel, *parse_vertex_path(args.paths));
  io::write_png(args.out, image);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (args.json) {
    nlohmann::ordered_json j;
    j["map"] = args.map;
    j["output"] = args.out;
    j["width"] = image.width;
    j["height"] = image.height;
    j["paths"] = args.paths;
    j["seconds"] = seconds;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "wrote " << args.out << " (" << image.width << " x " << image.height << ")\n";
  }
  return 0;
}

}  // namespace

void add_picture_command(CLI::App& app, Action& run) {
  auto args = std::make_shared<PictureArgs>();
  CLI::App* cmd = app.add_subcommand(
      "picture", "a PNG of a certified map: A and B in matching colours, and the morph at t = 0, 1/4, 1/2, 3/4, 1");
  cmd->add_option("MAP", args->map, "certified map file (.ismap or .ismapb)")->required();
  cmd->add_option("--out", args->out, "the PNG file to write (5 x 2 panels)")->required();
  cmd->add_option("--panel", args->panel, "pixels per square panel")->capture_default_str()->check(positive_count(4096));
  cmd->add_option("--paths", args->paths, "vertex paths of the morph row: linear, polar, arap or laplacian")
      ->capture_default_str()
      ->check(CLI::IsMember({"linear", "polar", "arap", "laplacian"}));
  cmd->add_flag("--json", args->json, "print one JSON object");
  cmd->callback([&run, args] { run = [args] { return run_picture(*args); }; });
}

}  // namespace ism::cli
