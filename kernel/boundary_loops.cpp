#include "kernel/boundary_loops.h"

#include <algorithm>

#include "kernel/error.h"

namespace ism {

std::vector<std::vector<Vertex_index>> boundary_loops(const Mesh& mesh) {
  std::vector<bool> visited(mesh.number_of_halfedges(), false);
  std::vector<std::vector<Vertex_index>> loops;
  for (Halfedge_index h : mesh.halfedges()) {
    if (!mesh.is_border(h) || visited[h.idx()]) continue;
    // The border cycle runs clockwise around the faces; its reverse is counterclockwise.
    std::vector<Vertex_index> loop;
    Halfedge_index g = h;
    do {
      visited[g.idx()] = true;
      loop.push_back(mesh.source(g));
      g = mesh.next(g);
    } while (g != h);
    std::reverse(loop.begin(), loop.end());
    const auto smallest = std::min_element(loop.begin(), loop.end());
    std::rotate(loop.begin(), smallest, loop.end());
    loops.push_back(std::move(loop));
  }
  std::sort(loops.begin(), loops.end(),
            [](const auto& a, const auto& b) { return a.front() < b.front(); });
  return loops;
}

std::vector<Vertex_index> rotate_loop_to(const std::vector<Vertex_index>& loop, Vertex_index start) {
  const auto it = std::find(loop.begin(), loop.end(), start);
  if (it == loop.end()) {
    throw PreconditionError("vertex " + std::to_string(start.idx()) + " is not on the boundary loop");
  }
  std::vector<Vertex_index> rotated(it, loop.end());
  rotated.insert(rotated.end(), loop.begin(), it);
  return rotated;
}

}  // namespace ism
