// `ism geometry-image MESH --size N --out F.pfm [--mesh-out F.obj]`: an octahedral
// (genus 0) or toroidal (genus 1) geometry image (algorithms/remesh/geometry_image.h)
// through a certified map onto the base domain. Exit 0 written, 1 when the map does
// not certify (nothing written), 2 for unusable input.
#include <algorithm>
#include <array>
#include <cmath>
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "algorithms/remesh/geometry_image.h"
#include "experiments/cli/base_domain_input.h"
#include "experiments/cli/commands.h"
#include "experiments/cli/output_guard.h"
#include "kernel/error.h"
#include "kernel/io/write_mesh.h"
#include "kernel/io/write_pfm.h"
#include "kernel/io/write_png.h"

namespace ism::cli {
namespace {

struct GeometryImageArgs {
  std::string mesh, out, mesh_out, preview, sphere_method = "simplify";
  std::size_t size = 257;
  bool json = false;
};

// The image with positions as colours, each coordinate scaled over its range: what a
// geometry image looks like in the papers. Row 0 of a PNG is the top.
io::RgbImage preview_image(const GeometryImage& image) {
  std::array<double, 3> low{1e300, 1e300, 1e300}, high{-1e300, -1e300, -1e300};
  for (const Point_3& p : image.pixels) {
    for (int k = 0; k < 3; ++k) {
      low[k] = std::min(low[k], p[k]);
      high[k] = std::max(high[k], p[k]);
    }
  }
  io::RgbImage out;
  out.width = out.height = static_cast<int>(image.size);
  out.rgb.reserve(3 * image.pixels.size());
  for (std::size_t row = 0; row < image.size; ++row) {
    const std::size_t j = image.size - 1 - row;
    for (std::size_t i = 0; i < image.size; ++i) {
      const Point_3& p = image.pixels[j * image.size + i];
      for (int k = 0; k < 3; ++k) {
        const double t = high[k] > low[k] ? (p[k] - low[k]) / (high[k] - low[k]) : 0.5;
        out.rgb.push_back(static_cast<std::uint8_t>(std::lround(255 * t)));
      }
    }
  }
  return out;
}

int run_geometry_image(const GeometryImageArgs& args) {
  for (const std::string& out : {args.out, args.mesh_out, args.preview}) {
    refuse_overwriting(out, {args.mesh});
    require_writable_file(out);
  }
  if (!args.mesh_out.empty() && args.mesh_out == args.out)
    throw InputError(args.out, "--out and --mesh-out name the same file");
  const DomainInput input =
      certified_domain_input(args.mesh, "auto", args.sphere_method, "geometry-image", [&args](BaseDomain domain) {
        if (domain == BaseDomain::octahedron && args.size % 2 == 0)
          throw InputError(args.mesh, "an octahedral geometry image (genus 0) needs an odd --size, e.g. 257 (got " +
                                          std::to_string(args.size) + ")");
        if (domain == BaseDomain::torus && args.size < 4)
          throw InputError(args.mesh, "a toroidal geometry image (genus 1) needs --size 4 or more (got " +
                                          std::to_string(args.size) + ")");
      });
  if (!input.map.certificate.valid) {
    print_uncertified(input.map, args.mesh);
    return 1;
  }
  const auto start = std::chrono::steady_clock::now();
  std::cerr << "geometry-image: sampling " << args.size << " x " << args.size << " pixels\n";
  const GeometryImage image = input.map.domain == BaseDomain::torus
                                  ? toroidal_geometry_image(input.mesh, input.map.torus, args.size)
                                  : octahedral_geometry_image(input.mesh, input.map.sphere_xyz, args.size);
  const double image_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::vector<std::array<double, 3>> pixels;
  pixels.reserve(image.pixels.size());
  for (const Point_3& p : image.pixels) pixels.push_back({p.x(), p.y(), p.z()});
  write_pfm(args.out, image.size, image.size, pixels);
  const char* kind = image.kind == GeometryImageKind::toroidal ? "toroidal" : "octahedral";
  // The image read as a surface only when something uses it (it is as large as the image).
  const bool want_surface = !args.mesh_out.empty() || args.json;
  const ImageSurface surface = want_surface ? image_surface(image) : ImageSurface{};
  if (!args.mesh_out.empty())
    write_obj_polygons(args.mesh_out, surface.points, surface.faces,
                       {std::string("ism geometry-image: the ") + kind + " " + std::to_string(args.size) + " x " +
                        std::to_string(args.size) + " image of " + args.mesh + " as a surface, " + input.map.method +
                        " (certified)"});
  if (!args.preview.empty()) io::write_png(args.preview, preview_image(image));
  if (args.json) {
    nlohmann::ordered_json j = domain_map_json(input.map);
    j["kind"] = kind;
    j["size"] = image.size;
    j["surface_vertices"] = surface.points.size();
    j["surface_faces"] = surface.faces.size();
    j["hausdorff_percent_of_diagonal"] = hausdorff_percent(input.mesh, surface.points, surface.faces, "geometry-image");
    j["map_seconds"] = input.seconds;
    j["image_seconds"] = image_seconds;
    j["output"] = args.out;
    j["preview_output"] = args.preview.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(args.preview);
    j["mesh_output"] = args.mesh_out.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(args.mesh_out);
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << kind << " geometry image of " << args.mesh << ": " << image.size << " x " << image.size
              << " pixels (map: " << input.map.method << ", certified)\n  written: " << args.out << "\n";
    if (!args.mesh_out.empty()) std::cout << "  written: " << args.mesh_out << "\n";
    if (!args.preview.empty()) std::cout << "  written: " << args.preview << "\n";
  }
  return 0;
}

}  // namespace

void add_geometry_image_command(CLI::App& app, Action& run) {
  CLI::App* cmd = app.add_subcommand(
      "geometry-image", "A geometry image: an octahedral (closed genus 0) or toroidal (closed genus 1) N x N image of "
                        "positions, sampled through a certified map onto the base domain");
  auto args = std::make_shared<GeometryImageArgs>();
  cmd->add_option("MESH", args->mesh, "mesh file (OBJ, OFF, PLY, STL), closed, genus 0 or 1")->required();
  cmd->add_option("--size", args->size, "pixels per side (odd for genus 0, at least 4 for genus 1)")->capture_default_str()->check(CLI::Range(2, 8193));
  cmd->add_option("--out", args->out, "the image as a Portable Float Map (.pfm, docs/remesh.md)")->required();
  cmd->add_option("--mesh-out", args->mesh_out, "also the image read as a surface (OBJ: triangles for genus 0, quads for genus 1)");
  cmd->add_option("--preview", args->preview, "also a PNG of the image, positions as colours");
  add_sphere_method_option(cmd, args->sphere_method);
  cmd->add_flag("--json", args->json, "print one JSON object (with the Hausdorff distance of the image's surface to the input)");
  cmd->callback([&run, args] { run = [args] { return run_geometry_image(*args); }; });
}

}  // namespace ism::cli
