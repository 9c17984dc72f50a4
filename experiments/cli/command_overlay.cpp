// `ism overlay A_UV.obj B_UV.obj --meshes A B --out merged.obj`: the exact mutual
// tessellation of two planar embeddings (as written by `ism param`) of one domain,
// written as Kanai's interpolation mesh: merged.obj carries the geometry on A's
// surface, merged.b.obj the same connectivity on B's surface. The overlay is certified
// as a map between the two meshes (exit 1 when it does not certify) before it is written.
#include <array>
#include <chrono>
#include <filesystem>
#include <future>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "algorithms/map/map_from_overlay.h"
#include "algorithms/morph/interpolation_mesh.h"
#include "algorithms/overlay/boundary_merge.h"
#include "algorithms/overlay/overlay.h"
#include "experiments/cli/certificate_json.h"
#include "experiments/cli/commands.h"
#include "experiments/cli/output_guard.h"
#include "kernel/error.h"
#include "kernel/io/read_mesh.h"
#include "kernel/io/write_mesh.h"
#include "kernel/run_both.h"
#include "validation/embedding_certificate.h"
#include "validation/map_certificate.h"

namespace ism::cli {
namespace {

struct OverlayArgs {
  std::string uv_a, uv_b, out;
  std::vector<std::string> meshes;
  bool json = false, sphere = false;
};

bool same_cycle(const Triangle& a, const Triangle& b) {
  for (int shift = 0; shift < 3; ++shift) {
    if (a[0] == b[shift] && a[1] == b[(shift + 1) % 3] && a[2] == b[(shift + 2) % 3]) return true;
  }
  return false;
}

// The points of an embedding file whose faces must be its mesh's faces.
std::vector<Point_3> read_embedding_points(const std::string& uv_file, const Mesh& mesh) {
  const TriangleSoup soup = read_triangle_soup(uv_file);
  if (soup.points.size() != mesh.number_of_vertices() || soup.triangles.size() != mesh.number_of_faces()) {
    throw InputError(uv_file, "has " + std::to_string(soup.points.size()) + " vertices and " +
                                  std::to_string(soup.triangles.size()) + " faces, its mesh " +
                                  std::to_string(mesh.number_of_vertices()) + " and " +
                                  std::to_string(mesh.number_of_faces()));
  }
  const std::vector<Triangle> faces = mesh_triangles(mesh);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    if (!same_cycle(soup.triangles[f], faces[f])) {
      throw InputError(uv_file, "face " + std::to_string(f) + " differs from its mesh's face " + std::to_string(f));
    }
  }
  return soup.points;
}

// A planar embedding (z = 0 everywhere), certified.
std::vector<Point_2> read_planar_embedding(const std::string& uv_file, const Mesh& mesh) {
  std::vector<Point_2> uv;
  const std::vector<Point_3> points = read_embedding_points(uv_file, mesh);
  for (std::size_t v = 0; v < points.size(); ++v) {
    if (points[v].z() != 0) {
      throw InputError(uv_file, "vertex " + std::to_string(v) + " has z != 0 (not a planar embedding; --sphere?)");
    }
    uv.emplace_back(points[v].x(), points[v].y());
  }
  const EmbeddingCertificate certificate = certify_disk_embedding(mesh, uv);
  if (!certificate.valid) throw InputError(uv_file, "not a certified embedding: " + certificate.failure);
  return uv;
}

// A sphere embedding, certified.
std::vector<Point_3> read_sphere_embedding(const std::string& file, const Mesh& mesh) {
  std::vector<Point_3> xyz = read_embedding_points(file, mesh);
  const EmbeddingCertificate certificate = certify_sphere_embedding(mesh, xyz);
  if (!certificate.valid) throw InputError(file, "not a certified sphere embedding: " + certificate.failure);
  return xyz;
}

std::string second_geometry_path(const std::string& out) {
  std::filesystem::path path(out);
  const std::string extension = path.extension().string();
  path.replace_extension();
  return path.string() + ".b" + (extension.empty() ? ".obj" : extension);
}

// f(0) and f(1) at once, on this thread and another: A's and B's halves of reading and
// checking share nothing. A's result (or error) comes first, as when they
// ran one after the other, whichever finishes first.
template <class F>
auto on_both(const F& f) {
  auto b = std::async(std::launch::async, f, 1);
  auto a = f(0);
  return std::make_pair(std::move(a), b.get());
}

int run_overlay(const OverlayArgs& args) {
  const auto start = std::chrono::steady_clock::now();
  const auto [mesh_a, mesh_b] = on_both([&args](int side) { return read_mesh(args.meshes.at(side)); });
  const std::array<const std::string*, 2> embedding{&args.uv_a, &args.uv_b};
  const std::array<const Mesh*, 2> mesh{&mesh_a, &mesh_b};
  MutualTessellation m;
  std::optional<BoundaryMergedPair> merged;  // set when the boundaries had to be merged
  try {
    if (args.sphere) {
      const auto [xyz_a, xyz_b] =
          on_both([&](int side) { return read_sphere_embedding(*embedding[side], *mesh[side]); });
      std::cerr << "overlay: " << mesh_a.number_of_faces() << " + " << mesh_b.number_of_faces() << " faces on the sphere\n";
      m = overlay_sphere({mesh_a, xyz_a}, {mesh_b, xyz_b});
    } else {
      const auto [uv_a, uv_b] = on_both([&](int side) { return read_planar_embedding(*embedding[side], *mesh[side]); });
      std::cerr << "overlay: " << mesh_a.number_of_faces() << " + " << mesh_b.number_of_faces() << " faces\n";
      try {
        m = overlay_planar({mesh_a, uv_a}, {mesh_b, uv_b});
      } catch (const PreconditionError&) {
        // The boundaries differ (e.g. two circle maps inscribe different polygons):
        // merge them, then overlay the refined pair.
        std::cerr << "overlay: merging the two boundaries first\n";
        merged = merge_boundaries({mesh_a, uv_a}, {mesh_b, uv_b});
        m = overlay_planar({merged->mesh_a, merged->uv_a}, {merged->mesh_b, merged->uv_b});
      }
    }
  } catch (const PreconditionError& e) {
    throw InputError(args.uv_a, std::string("cannot be overlaid with ") + args.uv_b + ": " + e.what());
  }
  const auto overlaid = std::chrono::steady_clock::now();
  // The overlay as a map between the meshes it was computed on, certified exactly
  // before anything is written; the interpolation mesh is that map's morph mesh.
  const Mesh& used_a = merged ? merged->mesh_a : mesh_a;
  const Mesh& used_b = merged ? merged->mesh_b : mesh_b;
  std::size_t centroids = 0;
  std::vector<std::uint32_t> node_of;
  const InterSurfaceMap map = map_from_overlay(m, args.sphere ? OverlayDomain::sphere : OverlayDomain::planar, used_a,
                                               used_b, "{}", &centroids, &node_of);
  const MapCertificate certificate = certify_map(map);
  if (!certificate.valid) {
    std::cout << "NOT certified: the overlay of " << args.uv_a << " and " << args.uv_b << ": check "
              << to_string(certificate.check) << " failed: " << certificate.message << "\n";
    return 1;
  }
  std::vector<std::string> outputs;
  std::size_t triangles = 0;
  if (!args.out.empty()) {
    for (const std::string& out : {args.out, second_geometry_path(args.out)})
      refuse_overwriting(out, {args.uv_a, args.uv_b, args.meshes[0], args.meshes[1]});
    const InterpolationMesh f_c = interpolation_mesh(map, node_of, centroids);
    triangles = f_c.triangles.size();
    const std::string out_b = second_geometry_path(args.out);
    const auto write_side = [&](int side) {
      write_obj(side == 0 ? args.out : out_b, side == 0 ? f_c.on_a : f_c.on_b, f_c.triangles,
                {"ism overlay: interpolation mesh, geometry on " + args.meshes[side]});
    };
    run_both(f_c.triangles.size(), [&] { write_side(0); }, [&] { write_side(1); });
    outputs = {args.out, out_b};
  }
  const double overlay_seconds = std::chrono::duration<double>(overlaid - start).count();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (args.json) {
    nlohmann::ordered_json j;
    j["vertices_a"] = mesh_a.number_of_vertices();
    j["vertices_b"] = mesh_b.number_of_vertices();
    j["boundary_merged"] = merged.has_value();
    j["inserted_boundary_vertices"] = merged ? merged->inserted_into_a + merged->inserted_into_b : 0;
    j["crossings"] = m.crossings;
    j["nodes"] = m.nodes.size();
    j["edges"] = m.edges;
    j["cells"] = m.cells.size();
    j["triangles"] = triangles;
    j["outputs"] = outputs;
    j["certified"] = certificate.valid;
    j["certificate"] = certificate_summary(certificate);
    j["overlay_seconds"] = overlay_seconds;
    j["seconds"] = seconds;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "overlay: " << m.nodes.size() << " nodes (" << m.crossings << " crossings), " << m.edges
              << " edges, " << m.cells.size() << " cells, certified a bijection (" << certificate.kernel << ")\n";
    for (const std::string& o : outputs) std::cout << "  written: " << o << "\n";
  }
  return 0;
}

}  // namespace

void add_overlay_command(CLI::App& app, Action& run) {
  CLI::App* cmd = app.add_subcommand("overlay", "Exact mutual tessellation of two embeddings of one domain "
                                                "(two `ism param --boundary square` maps, or two sphere maps)");
  auto args = std::make_shared<OverlayArgs>();
  cmd->add_option("A_UV", args->uv_a, "planar embedding of mesh A (OBJ with x y 0 per vertex)")->required();
  cmd->add_option("B_UV", args->uv_b, "planar embedding of mesh B")->required();
  cmd->add_option("--meshes", args->meshes, "the meshes A and B the embeddings belong to")->required()->expected(2);
  cmd->add_option("--out", args->out, "interpolation mesh: geometry on A here, on B in the same name with .b before the extension");
  cmd->add_flag("--sphere", args->sphere, "the inputs are sphere maps (`ism param --sphere`) of closed genus-0 meshes");
  cmd->add_flag("--json", args->json, "print one JSON object");
  cmd->callback([&run, args] { run = [args] { return run_overlay(*args); }; });
}

}  // namespace ism::cli
