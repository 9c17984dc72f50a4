#include "experiments/cli/certificate_json.h"

#include <iostream>

#include "experiments/cli/json_output.h"
#include "kernel/mesh_hash.h"

namespace ism::cli {

bool certified_for_use(const InterSurfaceMap& map, const std::string& file) {
  const MapCertificate certificate = certify_map(map);
  if (!certificate.valid)
    std::cerr << "error: " << file << ": the map does not certify (check " << to_string(certificate.check)
              << "): " << certificate.message << "\n";
  return certificate.valid;
}

nlohmann::ordered_json certificate_summary(const MapCertificate& c) {
  nlohmann::ordered_json j;
  j["valid"] = c.valid;
  j["kernel"] = c.kernel;
  j["hash_a"] = hash_hex(c.hash_a);
  j["hash_b"] = hash_hex(c.hash_b);
  j["counts"] = {{"nodes", c.nodes},
                 {"cells", c.cells},
                 {"fan_triangles", c.fan_triangles},
                 {"vertices_located", c.vertices_located},
                 {"interior_edges_paired", c.interior_edges_paired},
                 {"boundary_segments", c.boundary_segments},
                 {"faces_tiled", c.faces_tiled},
                 {"crossings", c.crossings},
                 {"paths", c.paths},
                 {"patches", c.patches},
                 {"features", c.features}};
  j["seconds"] = c.seconds;
  if (!c.valid) {
    const auto index = [](long long i) { return i < 0 ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(i); };
    j["failure"] = {{"check", to_string(c.check)},
                    {"meaning", describe(c.check)},
                    {"cell", index(c.cell)},
                    {"node", index(c.node)},
                    {"face", index(c.face)},
                    {"edge", c.edge_v0 < 0 ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json({c.edge_v0, c.edge_v1})},
                    {"message", c.message}};
  }
  return j;
}

nlohmann::ordered_json embedding_certificate_summary(const EmbeddingCertificate& c, const std::string& domain) {
  nlohmann::ordered_json j;
  j["certified"] = c.valid;
  j["faces"] = c.faces;
  j["flipped"] = c.flipped;
  j["degenerate"] = c.degenerate;
  j["min_signed_area"] = c.min_signed_area;
  j["worst_face"] = value_or_null(c.worst_face);
  if (domain == "disk") {
    j["boundary_simple"] = c.boundary_simple;
    j["boundary_counterclockwise"] = c.boundary_counterclockwise;
    j["winding_violations"] = c.winding_violations;
  } else {
    j["covering_degree"] = c.covering_degree;
  }
  j["failure"] = c.failure;
  return j;
}

}  // namespace ism::cli
