// The input stage shared by `ism remesh` and `ism geometry-image`: read a mesh, pick its
// base domain (auto: the octahedron for genus 0, the torus for genus 1), map it there and
// certify the map (algorithms/pipeline/base_domain_map.h), with progress on stderr.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "algorithms/pipeline/base_domain_map.h"
#include "kernel/mesh.h"

namespace ism::cli {

struct DomainInput {
  Mesh mesh;
  BaseDomainMap map;
  double seconds = 0;  // reading, mapping and certifying
};

// \throw InputError naming the mesh file when it cannot be read or does not fit the
//        domain (`domain` is auto, tetrahedron, octahedron or torus; `sphere_method`
//        one of ism param's --sphere-method names). `before_mapping` sees the chosen
//        domain first, to refuse options that do not fit it before any work.
DomainInput certified_domain_input(const std::string& mesh_path, const std::string& domain,
                                   const std::string& sphere_method, const std::string& command,
                                   const std::function<void(BaseDomain)>& before_mapping = {});

// The parameterization's keys of the --json report: domain, method, fallbacks and the
// certificate's own keys under "certificate".
nlohmann::ordered_json domain_map_json(const BaseDomainMap& map);

// The --sphere-method option both commands share.
void add_sphere_method_option(CLI::App* command, std::string& sphere_method);

// The symmetric Hausdorff distance of a resampled surface to the input, in percent of
// the input's bounding-box diagonal, sampled every 1/500 of that diagonal; `command`
// prefixes its progress line.
double hausdorff_percent(const Mesh& input, const std::vector<Point_3>& points,
                         const std::vector<std::vector<Index>>& faces, const std::string& command);

// The one-line verdict on stdout and the failure, for a map that does not certify.
void print_uncertified(const BaseDomainMap& map, const std::string& mesh_path);

}  // namespace ism::cli
