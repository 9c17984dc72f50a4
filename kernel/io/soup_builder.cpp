#include "kernel/io/soup_builder.h"

#include <algorithm>
#include <cmath>

#include "kernel/error.h"

namespace ism::io {

void SoupBuilder::add_point(double x, double y, double z, const std::string& where) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
    throw InputError(file_, "vertex " + std::to_string(soup_.points.size()) +
                                " has a non-finite coordinate", where);
  }
  soup_.points.emplace_back(x, y, z);
}

void SoupBuilder::add_face(const std::vector<long long>& corners, const std::string& where) {
  const std::string face = "face " + std::to_string(soup_.file_faces);
  if (corners.size() < 3) {
    throw InputError(file_, face + " has " + std::to_string(corners.size()) +
                                " corners, a face needs at least 3", where);
  }
  const auto count = static_cast<long long>(soup_.points.size());
  for (long long c : corners) {
    if (c < 0 || c >= count) {
      throw InputError(file_, face + " names vertex " + std::to_string(c) + ", but there are " +
                                  std::to_string(count) + " vertices (0-based)", where);
    }
  }
  std::vector<long long> sorted = corners;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
    const auto distinct = std::unique(sorted.begin(), sorted.end()) - sorted.begin();
    throw InputError(file_, face + " repeats a vertex (" + std::to_string(distinct) +
                                " distinct of " + std::to_string(corners.size()) + " corners)",
                     where);
  }
  // WARNING: a fan from the first corner is only a valid triangulation of convex
  // polygons. It is what the shared data's derived files use (pyramid_frame_tri.obj
  // splits quads a-b-c / a-c-d), so results stay comparable; a folded fan of a
  // non-convex polygon shows up in `ism info` as degenerate or inconsistent faces.
  const auto source = static_cast<Index>(soup_.file_faces);
  for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
    soup_.triangles.push_back({static_cast<Index>(corners[0]), static_cast<Index>(corners[k]),
                               static_cast<Index>(corners[k + 1])});
    soup_.source_face.push_back(source);
  }
  if (corners.size() > 3) ++soup_.polygons_triangulated;
  ++soup_.file_faces;
}

TriangleSoup SoupBuilder::finish() {
  if (soup_.file_faces == 0) {
    throw InputError(file_, soup_.points.empty() ? "no vertices and no faces"
                                                  : "no faces (a point cloud is not a mesh)");
  }
  if (soup_.polygons_triangulated > 0) {
    soup_.warnings.push_back(file_ + ": triangulated " +
                             std::to_string(soup_.polygons_triangulated) +
                             " polygon faces by a fan from each face's first corner; the mesh has " +
                             std::to_string(soup_.triangles.size()) + " triangles");
  }
  return std::move(soup_);
}

}  // namespace ism::io
