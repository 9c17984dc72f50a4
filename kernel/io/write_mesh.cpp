#include "kernel/io/write_mesh.h"

#include <array>
#include <charconv>
#include <fstream>

#include "kernel/error.h"

namespace ism {

std::string exact_decimal(double x) {
  std::array<char, 32> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), x);
  return error == std::errc() ? std::string(buffer.data(), end) : std::string("nan");
}

void write_obj(const std::string& path, const std::vector<Point_3>& points, const std::vector<Triangle>& triangles,
               const std::vector<std::string>& header) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path, "cannot be opened for writing");
  for (const std::string& line : header) out << "# " << line << "\n";
  for (const Point_3& p : points) {
    out << "v " << exact_decimal(p.x()) << " " << exact_decimal(p.y()) << " " << exact_decimal(p.z()) << "\n";
  }
  for (const Triangle& t : triangles) out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  out.flush();
  if (!out) throw InputError(path, "write error");
}

}  // namespace ism
