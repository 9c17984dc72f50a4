// Cross-check against CGAL's Surface_mesh_parameterization: the same weights and the
// same circular arc-length border give the same positions (CGAL's disk is the circle
// of radius 1/2 around (1/2, 1/2)).
#include <catch2/catch.hpp>

#include <CGAL/Surface_mesh_parameterization/Barycentric_mapping_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Circular_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Mean_value_coordinates_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include "algorithms/parameterization/disk_map.h"
#include "kernel/io/read_mesh.h"
#include "tests/test_paths.h"

namespace SMP = CGAL::Surface_mesh_parameterization;

namespace {

template <class Parameterizer>
double largest_difference(const std::string& file, ism::DiskMethod method) {
  ism::Mesh mesh = ism::read_mesh(ism::test::shared_mesh(file));
  ism::Halfedge_index border;
  for (ism::Halfedge_index h : mesh.halfedges()) {
    if (mesh.is_border(h)) {
      border = h;
      break;
    }
  }
  auto uv = mesh.add_property_map<ism::Vertex_index, ism::Point_2>("v:cgal_uv").first;
  using Border = SMP::Circular_border_arc_length_parameterizer_3<ism::Mesh>;
  const SMP::Error_code status = SMP::parameterize(mesh, Parameterizer(Border()), border, uv);
  REQUIRE(status == SMP::OK);

  ism::DiskMapOptions options;
  options.method = method;
  options.allow_fallback = false;
  options.boundary.start = mesh.source(border);
  const ism::DiskMap ours = ism::map_to_disk(mesh, options);
  double worst = 0;
  for (ism::Vertex_index v : mesh.vertices()) {
    const ism::Point_2 mapped(0.5 + 0.5 * ours.uv[v.idx()].x(), 0.5 + 0.5 * ours.uv[v.idx()].y());
    worst = std::max(worst, std::sqrt(CGAL::squared_distance(mapped, uv[v])));
  }
  return worst;
}

}  // namespace

TEST_CASE("Tutte and mean value maps equal CGAL's", "[algorithms][parameterization][cgal][shared]") {
  for (const char* file : {"cgal/nefertiti.off", "cgal/blob.off", "cgal/mushroom.off", "common-3d-test-models/woody.obj"}) {
    INFO(file);
    CHECK(largest_difference<SMP::Barycentric_mapping_parameterizer_3<ism::Mesh>>(file, ism::DiskMethod::tutte) < 1e-9);
    CHECK(largest_difference<SMP::Mean_value_coordinates_parameterizer_3<ism::Mesh>>(file, ism::DiskMethod::mean_value) < 1e-9);
  }
}
