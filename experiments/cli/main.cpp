// ism: certified inter-surface maps. The entry point only dispatches subcommands and
// turns the library's typed errors into one-line messages and exit statuses.
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "experiments/cli/commands.h"
#include "experiments/support/process_memory.h"
#include "kernel/error.h"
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
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: " << e.what() << " (see ism --help)\n";
    return 2;
  }
  try {
    return run();
  } catch (const ism::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const ism::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "error: " << e.path1().string() << ": " << e.code().message() << "\n";
    return 2;
  } catch (const nlohmann::json::exception& e) {
    std::cerr << "error: cannot write the JSON report: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory\n";
    return 3;
  } catch (const std::exception& e) {
    // A broken internal invariant (logic_error, out_of_range from .at(), ...): one
    // line and its own status instead of an abort.
    std::cerr << "error: internal: " << e.what() << "\n";
    return 4;
  }
}
