// The subcommands of `ism`. Each registers its options on the parent app and sets
// `run` to the action that executes when the subcommand is chosen; the action
// returns the process exit status (0 success, 1 a negative verdict, 2 bad input).
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace ism::cli {

using Action = std::function<int()>;

void add_info_command(CLI::App& app, Action& run);
void add_param_command(CLI::App& app, Action& run);
void add_overlay_command(CLI::App& app, Action& run);
void add_partition_command(CLI::App& app, Action& run);
void add_map_command(CLI::App& app, Action& run);
void add_certify_command(CLI::App& app, Action& run);
void add_morph_command(CLI::App& app, Action& run);
void add_transfer_command(CLI::App& app, Action& run);
void add_convert_command(CLI::App& app, Action& run);
void add_space_command(CLI::App& app, Action& run);
void add_blend_command(CLI::App& app, Action& run);
void add_picture_command(CLI::App& app, Action& run);
void add_remesh_command(CLI::App& app, Action& run);
void add_geometry_image_command(CLI::App& app, Action& run);

}  // namespace ism::cli
