// `ism convert IN OUT`: a map file between its text (.ismap) and binary (.ismapb) forms
// (docs/map-format.md). Lossless both ways: text -> binary -> text gives the same
// bytes. The map is read with every syntax and range check, not certified (convert
// changes no number; `ism certify` decides bijectivity).
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "experiments/cli/commands.h"
#include "experiments/cli/output_guard.h"
#include "kernel/io/map_file.h"

namespace ism::cli {
namespace {

struct ConvertArgs {
  std::string in, out;
  bool json = false;
};

int run_convert(const ConvertArgs& args) {
  const auto start = std::chrono::steady_clock::now();
  refuse_overwriting(args.out, {args.in});
  require_writable_file(args.out);
  const InterSurfaceMap map = read_map(args.in);
  const double read_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_map(args.out, map);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (args.json) {
    nlohmann::ordered_json j;
    j["input"] = args.in;
    j["output"] = args.out;
    j["nodes"] = map.nodes.size();
    j["cells"] = map.cell_count();
    j["read_seconds"] = read_seconds;
    j["seconds"] = seconds;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "wrote " << args.out << " (" << map.cell_count() << " cells)\n";
  }
  return 0;
}

}  // namespace

void add_convert_command(CLI::App& app, Action& run) {
  auto args = std::make_shared<ConvertArgs>();
  CLI::App* cmd = app.add_subcommand("convert", "convert a map file between text (.ismap) and binary (.ismapb)");
  cmd->add_option("IN", args->in, "map file, either form (recognized by its first bytes)")->required();
  cmd->add_option("OUT", args->out, "output: binary when it ends in .ismapb, text otherwise")->required();
  cmd->add_flag("--json", args->json, "print one JSON object");
  cmd->callback([&run, args] { run = [args] { return run_convert(*args); }; });
}

}  // namespace ism::cli
