// `ism certify M.ismap A B [--features PAIRS | --landmarks-a LA --landmarks-b LB]
// [--json]`: re-checks a saved map from the file alone (validation/map_certificate.h),
// against the meshes given, and with features that each feature's node is its pair. Exit 0 certified, 1 not
// bijective (the witness is printed), 2 when the files cannot be read or do not belong
// together.
#include <iostream>

#include "experiments/cli/certificate_json.h"
#include "experiments/cli/commands.h"
#include "experiments/cli/feature_options.h"
#include "kernel/error.h"
#include "kernel/io/map_file.h"
#include "kernel/io/read_mesh.h"
#include "kernel/mesh.h"
#include "kernel/topology.h"
#include "kernel/mesh_hash.h"

namespace ism::cli {
namespace {

struct CertifyArgs {
  std::string map, a, b;
  FeatureFiles features;  // optional: the pairs the map must honour
  bool json = false;
};

// The mesh as ISM reads it, checked against the map's copy by hash.
TriangleSoup read_matching(const std::string& file, const MapMesh& expected, char name) {
  TriangleSoup soup = read_triangle_soup(file);
  const std::uint64_t hash = mesh_hash(soup.points, soup.triangles);
  if (hash != expected.hash)
    throw InputError(file, std::string("is not the map's mesh ") + name + " (hash " + hash_hex(hash) + ", the map's " +
                               hash_hex(expected.hash) + ")");
  require_nondegenerate_faces(analyze_topology(soup), file);
  return soup;
}

int run_certify(const CertifyArgs& args) {
  const InterSurfaceMap map = read_map(args.map);
  const TriangleSoup a = read_matching(args.a, map.mesh_a, 'A');
  const TriangleSoup b = read_matching(args.b, map.mesh_b, 'B');
  MapCertifyOptions options;
  if (any_feature_file(args.features)) {
    require_one_feature_form(args.features, args.map);
    options.features = read_feature_files(args.features);
  }
  std::cerr << "certify: " << map.cell_count() << " cells, " << map.nodes.size() << " nodes\n";
  const MapCertificate certificate = certify_map(map, a.points, a.triangles, b.points, b.triangles, options);
  if (args.json) {
    nlohmann::ordered_json j;
    j["map"] = args.map;
    j["mesh_a"] = args.a;
    j["mesh_b"] = args.b;
    j["certified"] = certificate.valid;
    j["certificate"] = certificate_summary(certificate);
    std::cout << j.dump(2) << "\n";
  } else if (certificate.valid) {
    std::cout << "certified: " << args.map << " is a bijection between " << args.a << " and " << args.b << " ("
              << certificate.cells << " cells, " << certificate.fan_triangles << " fan triangles, "
              << certificate.crossings << " crossings; " << certificate.kernel << ")\n";
  } else {
    std::cout << "NOT certified: " << args.map << ": check " << to_string(certificate.check) << " failed: "
              << certificate.message << "\n";
  }
  return certificate.valid ? 0 : 1;
}

}  // namespace

void add_certify_command(CLI::App& app, Action& run) {
  auto args = std::make_shared<CertifyArgs>();
  CLI::App* cmd = app.add_subcommand("certify", "prove exactly that a saved map is a bijection between two meshes");
  cmd->add_option("MAP", args->map, "map file (.ismap or .ismapb)")->required();
  cmd->add_option("A", args->a, "the map's first mesh")->required();
  cmd->add_option("B", args->b, "the map's second mesh")->required();
  add_feature_options(*cmd, args->features);
  cmd->add_flag("--json", args->json, "print one JSON object");
  cmd->callback([&run, args] { run = [args] { return run_certify(*args); }; });
}

}  // namespace ism::cli
