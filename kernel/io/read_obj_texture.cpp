#include "kernel/io/read_obj_texture.h"

#include "kernel/error.h"
#include "kernel/io/read_file.h"
#include "kernel/io/text_scanner.h"

namespace ism {

namespace {

// A 1-based OBJ index, negative ones counting back from the last entry read so far.
long long resolve(long long index, std::size_t so_far, const std::string& file, const std::string& where,
                  const char* what) {
  if (index == 0) throw InputError(file, std::string(what) + " index 0 (OBJ indices start at 1)", where);
  const long long resolved = index > 0 ? index - 1 : static_cast<long long>(so_far) + index;
  if (resolved < 0) throw InputError(file, std::string("relative ") + what + " index reaches before the first", where);
  return resolved;
}

}  // namespace

ObjTexture read_obj_texture(const std::string& path, const TriangleSoup& soup) {
  return parse_obj_texture(io::read_file(path, "textured mesh"), path, soup);
}

ObjTexture parse_obj_texture(std::string_view text, const std::string& path, const TriangleSoup& soup) {
  io::reject_binary_bytes(text, path);
  ObjTexture texture;
  io::LineScanner lines(text, '#');
  std::string_view line;
  std::size_t vertices = 0;
  std::vector<std::pair<std::array<long long, 3>, std::string>> pending;  // texture corners, where
  while (lines.next_nonblank(line)) {
    const std::string_view keyword = io::next_token(line);
    if (keyword == "v") {
      ++vertices;
    } else if (keyword == "vt") {
      const std::string where = lines.where();
      const double u = io::parse_finite_double(io::next_token(line), path, where);
      const double v = io::has_token(line) ? io::parse_finite_double(io::next_token(line), path, where) : 0.0;
      texture.coordinates.push_back({u, v});
    } else if (keyword == "f" || keyword == "fo") {
      const std::string where = lines.where();
      std::vector<long long> vertex, coordinate;
      while (io::has_token(line)) {
        const std::string_view corner = io::next_token(line);
        const std::size_t slash = corner.find('/');
        const std::string_view t = slash == std::string_view::npos ? std::string_view() : corner.substr(slash + 1);
        const std::string_view t_index = t.substr(0, t.find('/'));
        if (t_index.empty()) throw InputError(path, "face corner " + io::quoted_token(corner) + " has no texture coordinate", where);
        vertex.push_back(resolve(io::parse_integer(corner.substr(0, slash), path, where), vertices, path, where, "vertex"));
        coordinate.push_back(resolve(io::parse_integer(t_index, path, where), texture.coordinates.size(), path, where,
                                     "texture coordinate"));
      }
      // Compared in 64 bits: an index past 2^32 must not wrap onto a valid one.
      const auto same = [](long long file_index, Index soup_index) { return file_index == static_cast<long long>(soup_index); };
      for (std::size_t k = 1; k + 1 < vertex.size(); ++k) {
        const std::size_t j = pending.size();
        if (j >= soup.triangles.size() || !same(vertex[0], soup.triangles[j][0]) ||
            !same(vertex[k], soup.triangles[j][1]) || !same(vertex[k + 1], soup.triangles[j][2]))
          throw InputError(path, "its faces differ from the mesh read from it (a degenerate or repeated face?)", where);
        pending.push_back({{coordinate[0], coordinate[k], coordinate[k + 1]}, where});
      }
    }
  }
  if (pending.size() != soup.triangles.size())
    throw InputError(path, "has " + std::to_string(pending.size()) + " textured triangles for " +
                               std::to_string(soup.triangles.size()) + " triangles");
  for (const auto& [corners, where] : pending) {
    for (const long long t : corners)
      if (t < 0 || t >= static_cast<long long>(texture.coordinates.size()))
        throw InputError(path, "texture coordinate " + std::to_string(t + 1) + " is out of range (the file has " +
                                   std::to_string(texture.coordinates.size()) + ")", where);
    texture.corners.push_back({static_cast<Index>(corners[0]), static_cast<Index>(corners[1]), static_cast<Index>(corners[2])});
  }
  return texture;
}

}  // namespace ism
