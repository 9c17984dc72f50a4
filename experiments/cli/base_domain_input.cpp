#include "experiments/cli/base_domain_input.h"

#include <chrono>
#include <iostream>

#include "algorithms/remesh/surface_distance.h"
#include "experiments/cli/certificate_json.h"
#include "kernel/error.h"
#include "kernel/topology.h"

namespace ism::cli {

DomainInput certified_domain_input(const std::string& mesh_path, const std::string& domain,
                                   const std::string& sphere_method, const std::string& command,
                                   const std::function<void(BaseDomain)>& before_mapping) {
  const auto start = std::chrono::steady_clock::now();
  DomainInput input;
  input.mesh = read_mesh_to_map(mesh_path);
  std::cerr << command << ": " << mesh_path << " (" << input.mesh.number_of_vertices() << " vertices, "
            << input.mesh.number_of_faces() << " faces)\n";
  try {
    BaseDomain chosen = BaseDomain::octahedron;
    if (domain == "auto") {
      const long long g = genus(input.mesh);
      if (g != 0 && g != 1)
        throw PreconditionError("genus " + std::to_string(g) +
                                " has no base domain here (octahedron and tetrahedron take genus 0, torus genus 1)");
      chosen = g == 0 ? BaseDomain::octahedron : BaseDomain::torus;
    } else {
      chosen = base_domain_from_string(domain);
    }
    if (before_mapping) before_mapping(chosen);
    BaseDomainMapOptions options;
    options.sphere.method = sphere_method_from_string(sphere_method);
    options.progress = [&command](const std::string& line) { std::cerr << command << ": " << line << "\n"; };
    input.map = certified_base_domain_map(input.mesh, chosen, options);
  } catch (const PreconditionError& e) {
    throw InputError(mesh_path, e.what());
  }
  input.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return input;
}

nlohmann::ordered_json domain_map_json(const BaseDomainMap& map) {
  nlohmann::ordered_json j;
  j["domain"] = to_string(map.domain);
  j["parameterization"] = map.method;
  j["fallbacks"] = map.fallbacks;
  j["certificate"] = embedding_certificate_summary(map.certificate, map.domain == BaseDomain::torus ? "torus" : "sphere");
  return j;
}

void add_sphere_method_option(CLI::App* command, std::string& sphere_method) {
  command
      ->add_option("--sphere-method", sphere_method,
                   "genus 0: the sphere embedding (auto, central, relaxation, simplify, tutte-lift; docs/param.md)")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "central", "relaxation", "simplify", "tutte-lift"}));
}

double hausdorff_percent(const Mesh& input, const std::vector<Point_3>& points,
                         const std::vector<std::vector<Index>>& faces, const std::string& command) {
  std::cerr << command << ": measuring the Hausdorff distance to the input\n";
  const double diagonal = bounding_box_diagonal(input);
  return 100 * symmetric_hausdorff_distance(input, points, faces, diagonal / 500) / diagonal;
}

void print_uncertified(const BaseDomainMap& map, const std::string& mesh_path) {
  std::cout << "NOT certified: the " << map.method << " map of " << mesh_path << " onto the " << to_string(map.domain)
            << ": " << map.certificate.failure << "; nothing written\n";
}

}  // namespace ism::cli
