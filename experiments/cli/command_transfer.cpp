// `ism transfer M.ismap --from a|b --attribute normals|colors|uv|values [--values F]
// --out OUT`: per-vertex attributes of one mesh carried to the other through the map
// (algorithms/transfer/transfer.h), written with the target mesh as OBJ (normals as
// vn, uv as vt, colours as `v x y z r g b`), or as text rows for `values`.
//
// Sources: normals are the source's area-weighted vertex normals (renormalized after
// blending); colors default to the source's positions scaled to its bounding box (the
// usual way to see a correspondence); uv, and colors when given, come from --values: a
// text file with one row per source vertex (2 numbers for uv, 3 for colors, any fixed
// count for values). texture: the source's textured OBJ as --values; the output is the
// map's merged mesh on the target with the source's per-corner texture coordinates.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "algorithms/transfer/texture_transfer.h"
#include "algorithms/transfer/transfer.h"
#include "experiments/cli/certificate_json.h"
#include "experiments/cli/commands.h"
#include "experiments/cli/json_output.h"
#include "experiments/cli/output_guard.h"
#include "experiments/cli/value_rows.h"
#include "kernel/error.h"
#include "kernel/io/map_file.h"
#include "kernel/io/read_mesh.h"
#include "kernel/io/read_obj_texture.h"
#include "kernel/io/write_mesh.h"

namespace ism::cli {
namespace {

struct TransferArgs {
  std::string map, from = "a", attribute = "normals", values, out;
  bool json = false;
};

// --attribute texture: the source's per-corner texture coordinates (its textured OBJ
// given as --values) on the map's merged mesh over the target (texture_transfer.h).
int run_texture_transfer(const TransferArgs& args, const InterSurfaceMap& map, bool from_a) {
  if (args.values.empty())
    throw InputError(args.map, "--attribute texture needs --values TEXTURED.obj (the source mesh with vt coordinates)");
  const MapMesh& source = from_a ? map.mesh_a : map.mesh_b;
  const TriangleSoup soup = read_triangle_soup(args.values);
  if (soup.points != source.points)
    throw InputError(args.values, "is not the map's mesh " + args.from + " (its vertices differ from those in " +
                                      args.map + ")");
  const ObjTexture texture = read_obj_texture(args.values, soup);
  TexturedSurface surface;
  try {
    surface = transfer_texture(map, from_a, soup.triangles, texture);
  } catch (const PreconditionError& e) {
    throw InputError(args.values, e.what());
  }
  std::cerr << "transfer: texture of mesh " << args.from << " onto " << surface.triangles.size()
            << " triangles of the merged mesh\n";
  write_obj_textured(args.out, surface.points, surface.triangles, surface.coordinates, surface.corners,
                     {"ism transfer: texture coordinates of " + args.values + " through " + args.map,
                      "the map's merged mesh on mesh " + std::string(from_a ? "b" : "a") +
                          "'s surface; use the source's texture image"});
  report_written(args.json,
                 {{"attribute", args.attribute},
                  {"from", args.from},
                  {"source_triangles", soup.triangles.size()},
                  {"target_vertices", surface.points.size()},
                  {"target_triangles", surface.triangles.size()},
                  {"texture_coordinates", surface.coordinates.size()}},
                 args.out);
  return 0;
}

int run_transfer(const TransferArgs& args) {
  refuse_overwriting(args.out, {args.map, args.values});
  require_writable_file(args.out);
  const InterSurfaceMap map = read_map(args.map);
  if (!certified_for_use(map, args.map)) return 1;
  const MapSide from = args.from == "a" ? MapSide::a : MapSide::b;
  const MapMesh& source = from == MapSide::a ? map.mesh_a : map.mesh_b;
  const MapMesh& target = from == MapSide::a ? map.mesh_b : map.mesh_a;
  if (args.attribute == "texture") return run_texture_transfer(args, map, from == MapSide::a);
  std::size_t stride = 0;
  std::vector<double> values;
  if (args.attribute == "normals") {
    if (!args.values.empty()) throw InputError(args.values, "--values is not used with --attribute normals");
    values = vertex_normals(source);
    stride = 3;
  } else if (args.attribute == "colors" && args.values.empty()) {
    values = position_colors(source);
    stride = 3;
  } else {
    if (args.values.empty()) throw InputError(args.map, "--attribute " + args.attribute + " needs --values FILE");
    stride = args.attribute == "uv" ? 2 : args.attribute == "colors" ? 3 : 0;
    values = read_value_rows(args.values, source.points.size(), stride, "the source mesh");
  }
  std::cerr << "transfer: " << args.attribute << " from mesh " << args.from << " (" << source.points.size()
            << " vertices) to " << target.points.size() << " vertices\n";
  std::vector<double> moved;
  try {
    moved = transfer_vertex_values(map, from, values, stride);
  } catch (const PreconditionError& e) {
    throw InputError(args.map, e.what());
  }
  if (args.attribute == "values") {
    std::ofstream out(args.out, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(args.out, "cannot be opened for writing");
    for (std::size_t v = 0; v < target.points.size(); ++v) {
      for (std::size_t c = 0; c < stride; ++c) out << (c ? " " : "") << exact_decimal(moved[stride * v + c]);
      out << "\n";
    }
    if (!out) throw InputError(args.out, "write error");
  } else {
    ObjAttributes attributes;
    for (std::size_t v = 0; v < target.points.size(); ++v) {
      const double* row = &moved[stride * v];
      if (args.attribute == "normals") {
        const double length = std::sqrt(row[0] * row[0] + row[1] * row[1] + row[2] * row[2]);
        attributes.normals.push_back(length > 0 ? std::array<double, 3>{row[0] / length, row[1] / length, row[2] / length}
                                                : std::array<double, 3>{0, 0, 0});
      } else if (args.attribute == "uv") {
        attributes.uvs.push_back({row[0], row[1]});
      } else {
        attributes.colors.push_back({row[0], row[1], row[2]});
      }
    }
    write_obj(args.out, target.points, target.triangles, attributes,
              {"ism transfer: " + args.attribute + " of mesh " + args.from + " through " + args.map});
  }
  report_written(args.json,
                 {{"attribute", args.attribute},
                  {"from", args.from},
                  {"source_vertices", source.points.size()},
                  {"target_vertices", target.points.size()},
                  {"stride", stride}},
                 args.out);
  return 0;
}

}  // namespace

void add_transfer_command(CLI::App& app, Action& run) {
  auto args = std::make_shared<TransferArgs>();
  CLI::App* cmd = app.add_subcommand("transfer", "carry per-vertex attributes, or a texture, from one mesh of a map to the other");
  cmd->add_option("MAP", args->map, "map file (.ismap or .ismapb)")->required();
  cmd->add_option("--from", args->from, "source mesh: a or b")->capture_default_str()->check(CLI::IsMember({"a", "b"}));
  cmd->add_option("--attribute", args->attribute, "normals, colors, uv, values or texture")
      ->capture_default_str()->check(CLI::IsMember({"normals", "colors", "uv", "values", "texture"}));
  cmd->add_option("--values", args->values,
                  "per-source-vertex rows (uv: 2 numbers, colors: 3, values: any); texture: the source's textured OBJ");
  cmd->add_option("--out", args->out, "output: the target mesh as OBJ with the attribute, or rows for values")->required();
  cmd->add_flag("--json", args->json, "print one JSON object");
  cmd->callback([&run, args] { run = [args] { return run_transfer(*args); }; });
}

}  // namespace ism::cli
