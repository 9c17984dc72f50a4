#include "kernel/torus_chart.h"

namespace ism {

std::array<Exact_point_2, 3> lifted_face(const Mesh& mesh, const TorusChart& chart, Face_index f) {
  // face_corners order: c0 = target(h0), c1 = target(next(h0)), c2 = target(next(next(h0))).
  const Halfedge_index h0 = mesh.halfedge(f);
  const Halfedge_index h1 = mesh.next(h0);
  const Halfedge_index h2 = mesh.next(h1);
  const Lattice_shift s1 = chart.shift[h1.idx()];
  const Lattice_shift s2 = chart.shift[h2.idx()];
  const auto exact = [&chart](Vertex_index v) {
    return Exact_point_2(chart.uv[v.idx()].x(), chart.uv[v.idx()].y());
  };
  const Exact_point_2 p0 = exact(mesh.target(h0));
  const Exact_point_2 p1 = exact(mesh.target(h1)) + Exact_kernel::Vector_2(s1[0], s1[1]);
  const auto sum = [](int x, int y) { return static_cast<double>(static_cast<long long>(x) + y); };
  const Exact_point_2 p2 = exact(mesh.target(h2)) + Exact_kernel::Vector_2(sum(s1[0], s2[0]), sum(s1[1], s2[1]));
  return {p0, p1, p2};
}

}  // namespace ism
