#include "kernel/io/read_mesh.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iterator>
#include <string_view>

#include "kernel/error.h"
#include "kernel/io/read_file.h"
#include "kernel/io/readers.h"

namespace ism {

MeshFormat mesh_format_from_path(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".obj") return MeshFormat::obj;
  if (extension == ".off") return MeshFormat::off;
  if (extension == ".ply") return MeshFormat::ply;
  if (extension == ".stl") return MeshFormat::stl;
  throw InputError(path, "unknown mesh format '" + extension + "' (expected .obj, .off, .ply or .stl)");
}

TriangleSoup parse_triangle_soup(const std::string& bytes, MeshFormat format, const std::string& name) {
  if (bytes.empty()) throw InputError(name, "empty file");
  // A UTF-8 byte order mark would otherwise hide the first OBJ statement.
  std::string_view text = bytes;
  if (format != MeshFormat::ply && format != MeshFormat::stl && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  switch (format) {
    case MeshFormat::obj: return io::read_obj(text, name);
    case MeshFormat::off: return io::read_off(text, name);
    case MeshFormat::ply: return io::read_ply(bytes, name);
    case MeshFormat::stl: return io::read_stl(bytes, name);
  }
  throw InputError(name, "unknown mesh format");
}

TriangleSoup read_triangle_soup(const std::string& path) {
  const MeshFormat format = mesh_format_from_path(path);
  return parse_triangle_soup(io::read_file(path, "mesh file"), format, path);
}

}  // namespace ism
