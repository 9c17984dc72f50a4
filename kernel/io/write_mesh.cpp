#include "kernel/io/write_mesh.h"

#include <array>
#include <charconv>
#include <cstdint>
#include <fstream>
#include <string_view>

#include "kernel/error.h"

namespace ism {

namespace {

// A file's text formatted with std::to_chars into a small buffer that goes to the
// file whenever it fills: the stream's per-token formatting took as long as computing
// what it writes, and holding the whole text in memory cost more in page faults.
class TextOut {
 public:
  explicit TextOut(const std::string& path) : path_(path), out_(path, std::ios::binary | std::ios::trunc) {
    if (!out_) throw InputError(path, "cannot be opened for writing");
    buffer_.reserve(capacity + 64);
  }
  TextOut& operator<<(std::string_view text) {
    buffer_.append(text);
    return spill();
  }
  TextOut& operator<<(char c) {
    buffer_.push_back(c);
    return spill();
  }
  // Shortest round-trip decimal, as exact_decimal.
  TextOut& operator<<(double x) { return put(x); }
  TextOut& operator<<(std::uint32_t i) { return put(i); }
  TextOut& operator<<(int i) { return put(i); }
  TextOut& operator<<(std::size_t i) { return put(i); }

  // Writes what is left; \throw InputError on a write error.
  void close() {
    flush();
    out_.flush();
    if (!out_) throw InputError(path_, "write error");
  }

 private:
  static constexpr std::size_t capacity = 1 << 16;

  template <class Number>
  TextOut& put(Number x) {
    std::array<char, 32> digits{};
    const auto [end, error] = std::to_chars(digits.data(), digits.data() + digits.size(), x);
    buffer_.append(error == std::errc() ? std::string_view(digits.data(), std::size_t(end - digits.data())) : "nan");
    return spill();
  }
  TextOut& spill() {
    if (buffer_.size() >= capacity) flush();
    return *this;
  }
  void flush() {
    out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    buffer_.clear();
  }

  std::string path_;
  std::ofstream out_;
  std::string buffer_;
};

void put_header(TextOut& out, const std::vector<std::string>& header) {
  for (const std::string& line : header) out << "# " << line << '\n';
}

void put_vertex(TextOut& out, const Point_3& p) { out << "v " << p.x() << ' ' << p.y() << ' ' << p.z(); }

}  // namespace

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
  TextOut out(path);
  put_header(out, header);
  const bool colors = !attributes.colors.empty();
  for (std::size_t v = 0; v < points.size(); ++v) {
    put_vertex(out, points[v]);
    if (colors)
      for (double c : attributes.colors.at(v)) out << ' ' << c;
    out << '\n';
  }
  for (const auto& t : attributes.uvs) out << "vt " << t[0] << ' ' << t[1] << '\n';
  for (const auto& n : attributes.normals) out << "vn " << n[0] << ' ' << n[1] << ' ' << n[2] << '\n';
  const bool uvs = !attributes.uvs.empty(), normals = !attributes.normals.empty();
  for (const Triangle& t : triangles) {
    out << 'f';
    for (Index corner : t) {
      const Index i = corner + 1;
      out << ' ' << i;
      if (uvs && normals) out << '/' << i << '/' << i;
      else if (uvs) out << '/' << i;
      else if (normals) out << "//" << i;
    }
    out << '\n';
  }
  out.close();
}

void write_obj_polygons(const std::string& path, const std::vector<Point_3>& points,
                        const std::vector<std::vector<Index>>& faces, const std::vector<std::string>& header) {
  TextOut out(path);
  put_header(out, header);
  for (const Point_3& p : points) {
    put_vertex(out, p);
    out << '\n';
  }
  for (const std::vector<Index>& face : faces) {
    out << 'f';
    for (const Index corner : face) out << ' ' << corner + 1;
    out << '\n';
  }
  out.close();
}

void write_obj_textured(const std::string& path, const std::vector<Point_3>& points,
                        const std::vector<Triangle>& triangles, const std::vector<std::array<double, 2>>& coordinates,
                        const std::vector<std::array<Index, 3>>& corners, const std::vector<std::string>& header) {
  TextOut out(path);
  put_header(out, header);
  for (const Point_3& p : points) {
    put_vertex(out, p);
    out << '\n';
  }
  for (const auto& t : coordinates) out << "vt " << t[0] << ' ' << t[1] << '\n';
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    out << 'f';
    for (int k = 0; k < 3; ++k) out << ' ' << triangles[f][k] + 1 << '/' << corners.at(f)[k] + 1;
    out << '\n';
  }
  out.close();
}

void write_ply(const std::string& path, const std::vector<Point_3>& points, const std::vector<Triangle>& triangles,
               const std::vector<std::pair<std::string, std::vector<int>>>& face_ints,
               const std::vector<std::string>& comment) {
  TextOut out(path);
  out << "ply\nformat ascii 1.0\n";
  for (const std::string& line : comment) out << "comment " << line << '\n';
  out << "element vertex " << points.size() << "\nproperty double x\nproperty double y\nproperty double z\n";
  out << "element face " << triangles.size() << "\nproperty list uchar int vertex_indices\n";
  for (const auto& property : face_ints) out << "property int " << property.first << '\n';
  out << "end_header\n";
  for (const Point_3& p : points) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    out << "3 " << triangles[f][0] << ' ' << triangles[f][1] << ' ' << triangles[f][2];
    for (const auto& property : face_ints) out << ' ' << property.second[f];
    out << '\n';
  }
  out.close();
}

}  // namespace ism
