#include "experiments/stress/closest_point_truth.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>

#include "kernel/error.h"

namespace ism::experiments {
namespace {

using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

std::vector<Point_3> closest_points(const Mesh& from, const Mesh& to) {
  Tree tree(faces(to).first, faces(to).second, to);
  tree.accelerate_distance_queries();
  std::vector<Point_3> out;
  out.reserve(from.number_of_vertices());
  for (Vertex_index v : from.vertices()) out.push_back(tree.closest_point(from.point(v)));
  return out;
}

}  // namespace

GroundTruth closest_point_truth(const Mesh& a, const Mesh& b) { return {closest_points(a, b), closest_points(b, a)}; }

GroundTruth same_vertex_truth(const Mesh& a, const Mesh& b) {
  if (a.number_of_vertices() != b.number_of_vertices())
    throw PreconditionError("same_vertex_truth: the meshes have different vertex counts");
  return {mesh_points(b), mesh_points(a)};
}

}  // namespace ism::experiments
