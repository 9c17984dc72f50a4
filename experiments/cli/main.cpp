// ism: certified inter-surface maps. The entry point only dispatches subcommands and
// turns the library's typed errors into one-line messages and exit statuses.
#include <iostream>
#include <optional>

#include "experiments/cli/commands.h"
#include "experiments/support/command_line.h"
#include "experiments/support/process_memory.h"
#include "kernel/io/text_scanner.h"

int main(int argc, char** argv) {
  ism::experiments::configure_process_memory();
  CLI::App app{"ism: certified inter-surface maps between triangle meshes of the same topology"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "ism 0.1.0");
  ism::cli::Action run;
  ism::cli::add_info_command(app, run);
  ism::cli::add_param_command(app, run);
  ism::cli::add_overlay_command(app, run);
  ism::cli::add_partition_command(app, run);
  ism::cli::add_map_command(app, run);
  ism::cli::add_certify_command(app, run);
  ism::cli::add_morph_command(app, run);
  ism::cli::add_transfer_command(app, run);
  ism::cli::add_convert_command(app, run);
  ism::cli::add_space_command(app, run);
  ism::cli::add_blend_command(app, run);
  ism::cli::add_picture_command(app, run);
  ism::cli::add_remesh_command(app, run);
  ism::cli::add_geometry_image_command(app, run);
  // CLI11 reports a mistyped command as "a subcommand is required": name it instead.
  if (argc > 1 && argv[1][0] != '-') {
    const std::string word = argv[1];
    std::string names;
    bool known = false;
    for (const CLI::App* command : app.get_subcommands([](CLI::App*) { return true; })) {
      known = known || command->get_name() == word;
      names += (names.empty() ? "" : ", ") + command->get_name();
    }
    if (!known) {
      std::cerr << "error: unknown command " << ism::io::quoted_token(word) << " (commands: " << names
                << "; see ism --help)\n";
      return 2;
    }
  }
  if (const std::optional<int> stop = ism::experiments::parse_command_line(app, argc, argv, "ism")) return *stop;
  return ism::experiments::run_reporting_errors(run);
}
