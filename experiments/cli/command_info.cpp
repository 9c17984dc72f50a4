// `ism info MESH [--json]`: the topological and validity facts of a mesh file.
// A file that parses is reported with exit 0 even when it is unusable for mapping;
// the facts (and `usable_for_mapping`, `problems`) say why.
#include <iostream>
#include <nlohmann/json.hpp>

#include "experiments/cli/commands.h"
#include "experiments/cli/json_output.h"
#include "kernel/io/read_mesh.h"
#include "kernel/topology.h"

namespace ism::cli {
namespace {

nlohmann::ordered_json to_json(const TriangleSoup& soup, const TopologyReport& t) {
  nlohmann::ordered_json j;
  j["vertices"] = t.vertices;
  j["faces"] = t.faces;
  j["edges"] = t.edges;
  j["components"] = t.components.size();
  j["boundary_loops"] = t.boundary_loops;
  j["boundary_edges"] = t.boundary_edges;
  j["euler_characteristic"] = t.euler_characteristic;
  const std::optional<long long> genus = t.genus();
  j["genus"] = value_or_null(genus);
  j["manifold"] = t.manifold();
  j["orientable"] = t.orientable();
  j["consistently_oriented"] = t.consistently_oriented();
  j["degenerate_faces"] = t.degenerate_faces.size();
  j["duplicate_faces"] = t.duplicate_faces.size();
  j["unreferenced_vertices"] = t.unreferenced_vertices.size();
  j["non_manifold_edges"] = t.non_manifold_edges.size();
  j["non_manifold_vertices"] = t.non_manifold_vertices.size();
  j["inconsistently_oriented_edges"] = t.inconsistently_oriented_edges;
  j["file_faces"] = soup.file_faces;
  j["polygons_triangulated"] = soup.polygons_triangulated;
  const std::vector<std::string> problems = t.mapping_problems();
  j["usable_for_mapping"] = problems.empty();
  j["problems"] = problems;
  nlohmann::ordered_json components = nlohmann::ordered_json::array();
  for (const ComponentTopology& c : t.components) {
    nlohmann::ordered_json jc;
    jc["vertices"] = c.vertices;
    jc["edges"] = c.edges;
    jc["faces"] = c.faces;
    jc["boundary_loops"] = c.boundary_loops;
    jc["euler_characteristic"] = c.euler_characteristic;
    jc["genus"] = value_or_null(c.genus);
    jc["manifold"] = c.manifold;
    jc["orientable"] = c.orientable;
    components.push_back(jc);
  }
  j["component_details"] = components;
  nlohmann::ordered_json edges = nlohmann::ordered_json::array();
  for (const auto& [a, b] : t.non_manifold_edges) edges.push_back({a, b});
  j["non_manifold_edge_list"] = edges;
  j["non_manifold_vertex_list"] = t.non_manifold_vertices;
  j["degenerate_face_list"] = t.degenerate_faces;
  j["duplicate_face_list"] = t.duplicate_faces;
  j["unreferenced_vertex_list"] = t.unreferenced_vertices;
  return j;
}

template <class List>
std::string first_few(const List& list) {
  constexpr std::size_t shown = 8;
  std::string text;
  for (std::size_t i = 0; i < list.size() && i < shown; ++i) {
    text += (i ? ", " : "") + std::to_string(list[i]);
  }
  if (list.size() > shown) text += ", ...";
  return list.empty() ? std::string() : " (" + text + ")";
}

void print_text(const std::string& path, const TriangleSoup& soup, const TopologyReport& t) {
  const std::optional<long long> genus = t.genus();
  std::cout << path << "\n"
            << "  vertices              " << t.vertices << "\n"
            << "  faces                 " << t.faces;
  if (soup.polygons_triangulated) std::cout << " (from " << soup.file_faces << " file faces)";
  std::cout << "\n"
            << "  edges                 " << t.edges << "\n"
            << "  components            " << t.components.size() << "\n"
            << "  boundary loops        " << t.boundary_loops << "\n"
            << "  euler characteristic  " << t.euler_characteristic << "\n"
            << "  genus                 " << (genus ? std::to_string(*genus) : "undefined") << "\n"
            << "  manifold              " << (t.manifold() ? "yes" : "no") << "\n"
            << "  orientable            " << (t.orientable() ? "yes" : "no") << "\n"
            << "  consistently oriented " << (t.consistently_oriented() ? "yes" : "no") << "\n";
  if (t.components.size() > 1) {
    std::cout << "  per-component genus   ";
    for (std::size_t c = 0; c < t.components.size(); ++c) {
      const auto& g = t.components[c].genus;
      std::cout << (c ? ", " : "") << (g ? std::to_string(*g) : "undefined");
    }
    std::cout << "\n";
  }
  std::cout << "  non-manifold edges    " << t.non_manifold_edges.size() << "\n"
            << "  non-manifold vertices " << t.non_manifold_vertices.size() << first_few(t.non_manifold_vertices) << "\n"
            << "  degenerate faces      " << t.degenerate_faces.size() << first_few(t.degenerate_faces) << "\n"
            << "  duplicate faces       " << t.duplicate_faces.size() << first_few(t.duplicate_faces) << "\n"
            << "  unreferenced vertices " << t.unreferenced_vertices.size() << first_few(t.unreferenced_vertices) << "\n";
  const std::vector<std::string> problems = t.mapping_problems();
  if (problems.empty()) {
    std::cout << "  usable for mapping    yes\n";
  } else {
    std::cout << "  usable for mapping    no:";
    for (const std::string& p : problems) std::cout << " " << p << ";";
    std::cout << "\n";
  }
}

}  // namespace

void add_info_command(CLI::App& app, Action& run) {
  CLI::App* info = app.add_subcommand("info", "Print the topology and validity facts of a mesh file "
                                              "(OBJ, OFF, PLY, STL)");
  auto path = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  info->add_option("MESH", *path, "mesh file")->required();
  info->add_flag("--json", *json, "print one JSON object instead of text");
  info->callback([&run, path, json] {
    run = [path, json] {
      const TriangleSoup soup = read_triangle_soup(*path);
      for (const std::string& warning : soup.warnings) std::cerr << "warning: " << warning << "\n";
      const TopologyReport topology = analyze_topology(soup);
      if (*json) {
        std::cout << to_json(soup, topology).dump(2) << "\n";
      } else {
        print_text(*path, soup, topology);
      }
      return 0;
    };
  });
}

}  // namespace ism::cli
