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
  write_obj(path, points, triangles, ObjAttributes{}, header);
}

void write_obj(const std::string& path, const std::vector<Point_3>& points, const std::vector<Triangle>& triangles,
               const ObjAttributes& attributes, const std::vector<std::string>& header) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path, "cannot be opened for writing");
  for (const std::string& line : header) out << "# " << line << "\n";
  const bool colors = !attributes.colors.empty();
  for (std::size_t v = 0; v < points.size(); ++v) {
    const Point_3& p = points[v];
    out << "v " << exact_decimal(p.x()) << " " << exact_decimal(p.y()) << " " << exact_decimal(p.z());
    if (colors)
      for (double c : attributes.colors.at(v)) out << " " << exact_decimal(c);
    out << "\n";
  }
  for (const auto& t : attributes.uvs) out << "vt " << exact_decimal(t[0]) << " " << exact_decimal(t[1]) << "\n";
  for (const auto& n : attributes.normals)
    out << "vn " << exact_decimal(n[0]) << " " << exact_decimal(n[1]) << " " << exact_decimal(n[2]) << "\n";
  const bool uvs = !attributes.uvs.empty(), normals = !attributes.normals.empty();
  for (const Triangle& t : triangles) {
    out << "f";
    for (Index corner : t) {
      const Index i = corner + 1;
      out << " " << i;
      if (uvs && normals) out << "/" << i << "/" << i;
      else if (uvs) out << "/" << i;
      else if (normals) out << "//" << i;
    }
    out << "\n";
  }
  out.flush();
  if (!out) throw InputError(path, "write error");
}

void write_obj_polygons(const std::string& path, const std::vector<Point_3>& points,
                        const std::vector<std::vector<Index>>& faces, const std::vector<std::string>& header) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path, "cannot be opened for writing");
  for (const std::string& line : header) out << "# " << line << "\n";
  for (const Point_3& p : points)
    out << "v " << exact_decimal(p.x()) << " " << exact_decimal(p.y()) << " " << exact_decimal(p.z()) << "\n";
  for (const std::vector<Index>& face : faces) {
    out << "f";
    for (const Index corner : face) out << " " << corner + 1;
    out << "\n";
  }
  out.flush();
  if (!out) throw InputError(path, "write error");
}

void write_obj_textured(const std::string& path, const std::vector<Point_3>& points,
                        const std::vector<Triangle>& triangles, const std::vector<std::array<double, 2>>& coordinates,
                        const std::vector<std::array<Index, 3>>& corners, const std::vector<std::string>& header) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path, "cannot be opened for writing");
  for (const std::string& line : header) out << "# " << line << "\n";
  for (const Point_3& p : points)
    out << "v " << exact_decimal(p.x()) << " " << exact_decimal(p.y()) << " " << exact_decimal(p.z()) << "\n";
  for (const auto& t : coordinates) out << "vt " << exact_decimal(t[0]) << " " << exact_decimal(t[1]) << "\n";
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    out << "f";
    for (int k = 0; k < 3; ++k) out << " " << triangles[f][k] + 1 << "/" << corners.at(f)[k] + 1;
    out << "\n";
  }
  out.flush();
  if (!out) throw InputError(path, "write error");
}

void write_ply(const std::string& path, const std::vector<Point_3>& points, const std::vector<Triangle>& triangles,
               const std::vector<std::pair<std::string, std::vector<int>>>& face_ints,
               const std::vector<std::string>& comment) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path, "cannot be opened for writing");
  out << "ply\nformat ascii 1.0\n";
  for (const std::string& line : comment) out << "comment " << line << "\n";
  out << "element vertex " << points.size() << "\nproperty double x\nproperty double y\nproperty double z\n";
  out << "element face " << triangles.size() << "\nproperty list uchar int vertex_indices\n";
  for (const auto& property : face_ints) out << "property int " << property.first << "\n";
  out << "end_header\n";
  for (const Point_3& p : points) {
    out << exact_decimal(p.x()) << " " << exact_decimal(p.y()) << " " << exact_decimal(p.z()) << "\n";
  }
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    out << "3 " << triangles[f][0] << " " << triangles[f][1] << " " << triangles[f][2];
    for (const auto& property : face_ints) out << " " << property.second[f];
    out << "\n";
  }
  out.flush();
  if (!out) throw InputError(path, "write error");
}

}  // namespace ism
