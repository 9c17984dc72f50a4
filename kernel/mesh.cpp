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

Mesh read_mesh(const std::string& path) {
  const TriangleSoup soup = read_triangle_soup(path);
  const TopologyReport topology = analyze_topology(soup);
  if (!topology.manifold() || !topology.consistently_oriented() || !topology.duplicate_faces.empty()) {
    std::string problems;
    for (const std::string& p : topology.mapping_problems()) problems += (problems.empty() ? "" : ", ") + p;
    throw InputError(path, "not a consistently oriented manifold mesh: " + problems);
  }
  return build_mesh(soup);
}

}  // namespace ism
