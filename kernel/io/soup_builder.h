// Internal: collects points and faces from a reader, checks each as it arrives and
// fan-triangulates polygons, so that every reader enforces the same invariants of
// TriangleSoup and reports violations the same way.
#pragma once

#include <string>
#include <vector>

#include "kernel/triangle_soup.h"

namespace ism::io {

class SoupBuilder {
 public:
  explicit SoupBuilder(std::string file) : file_(std::move(file)) {}

  // Throws unless the coordinates are finite.
  void add_point(double x, double y, double z, const std::string& where);

  // `corners` are 0-based indices (any integer type widened to long long). Throws on
  // an index out of range, fewer than 3 corners, or a repeated corner.
  void add_face(const std::vector<long long>& corners, const std::string& where);

  std::size_t point_count() const { return soup_.points.size(); }
  const std::string& file() const { return file_; }

  // Throws when no face was read; adds the triangulation warning.
  TriangleSoup finish();

 private:
  std::string file_;
  TriangleSoup soup_;
};

}  // namespace ism::io
