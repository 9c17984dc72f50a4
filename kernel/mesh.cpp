#include "kernel/mesh.h"

#include <string>

#include "kernel/error.h"
#include "kernel/io/read_mesh.h"
#include "kernel/topology.h"

namespace ism {

Mesh build_mesh(const TriangleSoup& soup) {
  Mesh mesh;
  mesh.reserve(soup.points.size(), 3 * soup.triangles.size() / 2, soup.triangles.size());
  for (const Point_3& p : soup.points) mesh.add_vertex(p);
  for (std::size_t t = 0; t < soup.triangles.size(); ++t) {
    const Triangle& tri = soup.triangles[t];
    const Face_index f = mesh.add_face(Vertex_index(tri[0]), Vertex_index(tri[1]), Vertex_index(tri[2]));
    if (f == Mesh::null_face()) {
      throw PreconditionError("build_mesh: face " + std::to_string(t) +
                              " would make the mesh non-manifold or inconsistently oriented");
    }
  }
  return mesh;
}

std::vector<Halfedge_index> outgoing_halfedges_ccw(const Mesh& mesh, Vertex_index v) {
  std::vector<Halfedge_index> out;
  for_each_outgoing_ccw(mesh, v, [&](Halfedge_index h) { out.push_back(h); });
  return out;
}

std::array<Vertex_index, 3> face_corners(Face_index f, const Mesh& mesh) {
  const Halfedge_index h = mesh.halfedge(f);
  return {mesh.target(h), mesh.target(mesh.next(h)), mesh.target(mesh.next(mesh.next(h)))};
}

std::vector<Triangle> mesh_triangles(const Mesh& mesh) {
  std::vector<Triangle> triangles;
  triangles.reserve(mesh.number_of_faces());
  for (Face_index f : mesh.faces()) {
    const auto c = face_corners(f, mesh);
    triangles.push_back({c[0].idx(), c[1].idx(), c[2].idx()});
  }
  return triangles;
}

std::vector<Point_3> mesh_points(const Mesh& mesh) {
  std::vector<Point_3> points;
  points.reserve(mesh.number_of_vertices());
  for (Vertex_index v : mesh.vertices()) points.push_back(mesh.point(v));
  return points;
}

namespace {

Mesh checked_mesh(const TriangleSoup& soup, const TopologyReport& topology, const std::string& path) {
  if (!topology.manifold() || !topology.consistently_oriented() || !topology.duplicate_faces.empty()) {
    std::string problems;
    for (const std::string& p : topology.mapping_problems()) problems += (problems.empty() ? "" : ", ") + p;
    throw InputError(path, "not a consistently oriented manifold mesh: " + problems);
  }
  return build_mesh(soup);
}

}  // namespace

Mesh read_mesh(const std::string& path) {
  const TriangleSoup soup = read_triangle_soup(path);
  return checked_mesh(soup, analyze_topology(soup), path);
}

void require_nondegenerate_faces(const TopologyReport& topology, const std::string& path) {
  if (topology.degenerate_faces.empty()) return;
  throw InputError(path, "face " + std::to_string(topology.degenerate_faces.front()) +
                             " has exactly collinear corners (" + std::to_string(topology.degenerate_faces.size()) +
                             " degenerate faces): no map onto or from it is bijective in space");
}

Mesh read_mesh_to_map(const std::string& path) {
  const TriangleSoup soup = read_triangle_soup(path);
  const TopologyReport topology = analyze_topology(soup);
  require_nondegenerate_faces(topology, path);
  return checked_mesh(soup, topology, path);
}

}  // namespace ism
