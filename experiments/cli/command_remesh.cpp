// `ism remesh MESH --level K --out F.obj`: semi-regular remeshing over a base domain
// (algorithms/remesh/semiregular_remesh.h). Exit 0 written, 1 when the map onto the
// domain does not certify (nothing written), 2 for unusable input.
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "algorithms/remesh/semiregular_remesh.h"
#include "experiments/cli/base_domain_input.h"
#include "experiments/cli/commands.h"
#include "experiments/cli/output_guard.h"
#include "kernel/io/write_mesh.h"

namespace ism::cli {
namespace {

struct RemeshArgs {
  std::string mesh, out, domain = "auto", sphere_method = "simplify";
  int level = 4;
  bool json = false;
};

int run_remesh(const RemeshArgs& args) {
  refuse_overwriting(args.out, {args.mesh});
  require_writable_file(args.out);
  const DomainInput input = certified_domain_input(args.mesh, args.domain, args.sphere_method, "remesh");
  if (!input.map.certificate.valid) {
    print_uncertified(input.map, args.mesh);
    return 1;
  }
  const auto start = std::chrono::steady_clock::now();
  std::cerr << "remesh: resampling at level " << args.level << "\n";
  const Remesh r = input.map.domain == BaseDomain::torus
                       ? remesh_over_torus(input.mesh, input.map.torus, args.level)
                       : remesh_over_polyhedron(input.mesh, input.map.sphere_xyz, input.map.domain, args.level);
  const double remesh_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_obj(args.out, r.points, r.triangles,
            {"ism remesh of " + args.mesh + " over the " + std::string(to_string(input.map.domain)) + ", level " +
                 std::to_string(args.level) + ", " + input.map.method + " (certified)"});
  if (args.json) {
    std::vector<std::vector<Index>> faces;
    for (const Triangle& t : r.triangles) faces.push_back({t[0], t[1], t[2]});
    nlohmann::ordered_json j = domain_map_json(input.map);
    j["level"] = args.level;
    j["vertices"] = r.points.size();
    j["faces"] = r.triangles.size();
    j["hausdorff_percent_of_diagonal"] = hausdorff_percent(input.mesh, r.points, faces, "remesh");
    j["map_seconds"] = input.seconds;
    j["remesh_seconds"] = remesh_seconds;
    j["output"] = args.out;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "remeshed " << args.mesh << " over the " << to_string(input.map.domain) << " at level " << args.level
              << ": " << r.points.size() << " vertices, " << r.triangles.size() << " faces (map: " << input.map.method
              << ", certified)\n  written: " << args.out << "\n";
  }
  return 0;
}

}  // namespace

void add_remesh_command(CLI::App& app, Action& run) {
  CLI::App* cmd = app.add_subcommand(
      "remesh", "Semi-regular remeshing: map a closed genus-0 or genus-1 mesh onto a base domain (tetrahedron, "
                "octahedron, 9-vertex torus), certify the map exactly, resample by regular subdivision of the domain");
  auto args = std::make_shared<RemeshArgs>();
  cmd->add_option("MESH", args->mesh, "mesh file (OBJ, OFF, PLY, STL), closed, genus 0 or 1")->required();
  cmd->add_option("--domain", args->domain, "auto (octahedron for genus 0, torus for genus 1), tetrahedron, octahedron, torus")
      ->capture_default_str()->check(CLI::IsMember({"auto", "tetrahedron", "octahedron", "torus"}));
  cmd->add_option("--level", args->level, "rounds of 1-to-4 subdivision of the domain")
      ->capture_default_str()->check(CLI::Range(0, 9));
  cmd->add_option("--out", args->out, "the remeshed surface (OBJ)")->required();
  add_sphere_method_option(cmd, args->sphere_method);
  cmd->add_flag("--json", args->json, "print one JSON object (with the Hausdorff distance to the input)");
  cmd->callback([&run, args] { run = [args] { return run_remesh(*args); }; });
}

}  // namespace ism::cli
