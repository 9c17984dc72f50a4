// `ism param MESH ...`: a certified disk, sphere or flat torus parameterization of one mesh.
// Exit 0 when the exact certificate holds, 1 when it does not (nothing is written
// then, unless --write-uncertified), 2 for unusable input.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "algorithms/parameterization/disk_map.h"
#include "algorithms/parameterization/sphere_map.h"
#include "algorithms/pipeline/base_domain_map.h"
#include "experiments/cli/certificate_json.h"
#include "experiments/cli/commands.h"
#include "experiments/cli/output_guard.h"
#include "experiments/cli/json_output.h"
#include "kernel/error.h"
#include "kernel/io/write_mesh.h"
#include "kernel/mesh.h"
#include "validation/embedding_certificate.h"

namespace ism::cli {
namespace {

struct ParamArgs {
  std::string mesh, out, method = "eck", boundary = "circle", corners, polygon, sphere_method = "auto";
  bool sphere = false, torus = false, json = false, no_fallback = false, write_uncertified = false;
};

std::vector<Vertex_index> parse_corners(const std::string& text, const Mesh& mesh, const std::string& file) {
  std::vector<Vertex_index> corners;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    unsigned long index = 0;
    try {
      index = std::stoul(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size()) throw InputError(file, "--corners: '" + item + "' is not a vertex index");
    if (index >= mesh.number_of_vertices()) {
      throw InputError(file, "--corners: vertex " + item + " is out of range (the mesh has " +
                                 std::to_string(mesh.number_of_vertices()) + " vertices)");
    }
    corners.emplace_back(static_cast<std::uint32_t>(index));
  }
  return corners;
}

// "x0,y0;x1,y1;..." -> points.
std::vector<Point_2> parse_polygon(const std::string& text, const std::string& file) {
  std::vector<Point_2> polygon;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ';')) {
    const std::size_t comma = item.find(',');
    try {
      std::size_t used_x = 0, used_y = 0;
      const std::string xs = item.substr(0, comma), ys = comma == std::string::npos ? "" : item.substr(comma + 1);
      const double x = std::stod(xs, &used_x), y = std::stod(ys, &used_y);
      if (used_x != xs.size() || used_y != ys.size() || !std::isfinite(x) || !std::isfinite(y)) throw std::invalid_argument(item);
      polygon.emplace_back(x, y);
    } catch (const std::exception&) {
      throw InputError(file, "--polygon: '" + item + "' is not a point 'x,y'");
    }
  }
  return polygon;
}

int run_param(const ParamArgs& args) {
  const auto start = std::chrono::steady_clock::now();
  refuse_overwriting(args.out, {args.mesh});
  require_writable_file(args.out);
  if (!args.corners.empty() && (args.sphere || args.torus || args.boundary == "circle")) {
    throw InputError(args.mesh, "--corners needs --boundary square, ngon or polygon");
  }
  const Mesh mesh = read_mesh(args.mesh);
  std::cerr << "param: " << args.mesh << " (" << mesh.number_of_vertices() << " vertices, "
            << mesh.number_of_faces() << " faces)\n";
  std::vector<Point_3> out_points;
  std::vector<std::string> fallbacks;
  std::string method_name, method_used;
  EmbeddingCertificate certificate;
  nlohmann::ordered_json extra;
  std::vector<std::array<double, 2>> torus_coordinates;  // --torus: per corner, lifted
  std::vector<std::array<Index, 3>> torus_corners;
  try {
    if (args.torus) {
      // The pipeline's certified torus map, with its weight fallback (docs/remesh.md).
      BaseDomainMapOptions options;
      options.progress = [](const std::string& line) { std::cerr << "param: " << line << "\n"; };
      const BaseDomainMap map = certified_base_domain_map(mesh, BaseDomain::torus, options);
      certificate = map.certificate;
      out_points = mesh_points(mesh);
      fallbacks = map.fallbacks;
      method_name = "flat torus";
      method_used = map.method;
      for (const Face_index f : mesh.faces()) {
        const std::array<Exact_point_2, 3> lift = lifted_face(mesh, map.torus, f);
        std::array<Index, 3> corners{};
        for (int k = 0; k < 3; ++k) {
          const Point_2 p = round_to_double(lift[k]);
          corners[k] = static_cast<Index>(torus_coordinates.size());
          torus_coordinates.push_back({p.x(), p.y()});
        }
        torus_corners.push_back(corners);
      }
    } else if (args.sphere) {
      SphereMapOptions options;
      options.method = sphere_method_from_string(args.sphere_method);
      options.allow_fallback = !args.no_fallback;
      const SphereMap map = map_to_sphere(mesh, options);
      std::cerr << "param: certifying the sphere map exactly\n";
      certificate = certify_sphere_embedding(mesh, map.xyz);
      out_points = map.xyz;
      fallbacks = map.fallbacks;
      method_name = to_string(options.method);
      method_used = to_string(map.method_used);
      extra["star_shaped"] = map.star_shaped;
    } else {
      DiskMapOptions options;
      options.method = disk_method_from_string(args.method);
      options.allow_fallback = !args.no_fallback;
      if (args.boundary == "circle") options.boundary.shape = BoundaryShape::circle;
      else if (args.boundary == "square") options.boundary.shape = BoundaryShape::square;
      else if (args.boundary == "ngon") options.boundary.shape = BoundaryShape::regular_polygon;
      else if (args.boundary == "polygon") options.boundary.shape = BoundaryShape::convex_polygon;
      else throw InputError(args.mesh, "--boundary must be circle, square, ngon or polygon, not '" + args.boundary + "'");
      if (options.boundary.shape == BoundaryShape::convex_polygon) {
        if (args.polygon.empty()) throw InputError(args.mesh, "--boundary polygon needs --polygon and --corners");
        options.boundary.polygon = parse_polygon(args.polygon, args.mesh);
      } else if (!args.polygon.empty()) {
        throw InputError(args.mesh, "--polygon needs --boundary polygon");
      }
      if (!args.corners.empty()) options.boundary.corners = parse_corners(args.corners, mesh, args.mesh);
      if (options.boundary.shape == BoundaryShape::regular_polygon && options.boundary.corners.size() < 3) {
        throw InputError(args.mesh, "--boundary ngon needs --corners with at least 3 boundary vertices");
      }
      const DiskMap map = map_to_disk(mesh, options);
      std::cerr << "param: certifying the disk map exactly\n";
      certificate = certify_disk_embedding(mesh, map.uv);
      for (const Point_2& p : map.uv) out_points.emplace_back(p.x(), p.y(), 0.0);
      fallbacks = map.fallbacks;
      method_name = to_string(options.method);
      method_used = to_string(map.method_used);
      extra["boundary"] = args.boundary;
    }
  } catch (const PreconditionError& e) {
    throw InputError(args.mesh, e.what());
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const std::string domain = args.torus ? "torus" : args.sphere ? "sphere" : "disk";
  const bool write = !args.out.empty() && (certificate.valid || args.write_uncertified);
  if (write) {
    std::vector<std::string> header{"ism param " + domain + " map of " + args.mesh,
                                    "method " + method_used + (certificate.valid ? ", certified" : ", NOT CERTIFIED: " + certificate.failure)};
    if (args.torus) {
      header.push_back("texture coordinates: each face's corners lifted together on the flat torus (repeat the texture)");
      write_obj_textured(args.out, out_points, mesh_triangles(mesh), torus_coordinates, torus_corners, header);
    } else {
      write_obj(args.out, out_points, mesh_triangles(mesh), header);
    }
  }
  if (args.json) {
    nlohmann::ordered_json j;
    j["method"] = method_name;
    j["method_used"] = method_used;
    j["domain"] = domain;
    const nlohmann::ordered_json checks = embedding_certificate_summary(certificate, domain);
    for (const auto& [key, value] : checks.items()) j[key] = value;
    for (const auto& [key, value] : extra.items()) j[key] = value;
    j["fallbacks"] = fallbacks;
    j["output"] = write ? nlohmann::ordered_json(args.out) : nlohmann::ordered_json(nullptr);
    j["seconds"] = seconds;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << (certificate.valid ? "certified" : "NOT certified") << ": " << domain
              << " map by " << method_used << ", " << certificate.faces << " faces, " << certificate.flipped
              << " flipped, " << certificate.degenerate << " degenerate, min signed area "
              << exact_decimal(certificate.min_signed_area) << "\n";
    for (const std::string& f : fallbacks) std::cout << "  fallback: " << f << "\n";
    if (!certificate.valid) std::cout << "  failure: " << certificate.failure << "\n";
    if (write) std::cout << "  written: " << args.out << "\n";
  }
  return certificate.valid ? 0 : 1;
}

}  // namespace

void add_param_command(CLI::App& app, Action& run) {
  CLI::App* cmd = app.add_subcommand("param", "Parameterize a mesh on a disk (one boundary loop) or on the sphere "
                                              "(closed genus 0), certify the result exactly");
  auto args = std::make_shared<ParamArgs>();
  cmd->add_option("MESH", args->mesh, "mesh file (OBJ, OFF, PLY, STL)")->required();
  cmd->add_option("--method", args->method, "disk map: tutte, floater, harmonic, eck, meanvalue, area")
      ->capture_default_str()->check(CLI::IsMember({"tutte", "floater", "harmonic", "eck", "meanvalue", "area"}));
  cmd->add_option("--boundary", args->boundary, "disk boundary: circle, square, ngon or polygon")
      ->capture_default_str()->check(CLI::IsMember({"circle", "square", "ngon", "polygon"}));
  cmd->add_option("--polygon", args->polygon,
                  "--boundary polygon: the corners' positions 'x0,y0;x1,y1;...', strictly convex, counterclockwise");
  cmd->add_option("--corners", args->corners,
                  "comma-separated 0-based boundary vertices at the polygon's corners, in boundary order");
  CLI::Option* sphere = cmd->add_flag("--sphere", args->sphere, "map a closed genus-0 mesh onto the unit sphere instead");
  cmd->add_flag("--torus", args->torus,
                "map a closed genus-1 mesh onto the flat torus instead (--out: the mesh with per-corner texture "
                "coordinates, docs/remesh.md)")
      ->excludes(sphere);
  cmd->add_option("--sphere-method", args->sphere_method, "sphere map: auto, central, relaxation, simplify, tutte-lift")
      ->capture_default_str()->check(CLI::IsMember({"auto", "central", "relaxation", "simplify", "tutte-lift"}));
  cmd->add_option("--out", args->out, "write the embedding as OBJ (x y 0 for disks, unit vectors for spheres)");
  cmd->add_flag("--no-fallback", args->no_fallback, "report the chosen method's own result, without repair");
  cmd->add_flag("--write-uncertified", args->write_uncertified, "write --out even when the certificate fails");
  cmd->add_flag("--json", args->json, "print one JSON object");
  cmd->callback([&run, args] { run = [args] { return run_param(*args); }; });
}

}  // namespace ism::cli
