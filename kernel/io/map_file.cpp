#include "kernel/io/map_file.h"

#include <fstream>
#include <limits>

#include "kernel/error.h"
#include "kernel/io/map_file_binary.h"
#include "kernel/io/read_file.h"
#include "kernel/io/text_scanner.h"
#include "kernel/io/write_mesh.h"
#include "kernel/mesh_hash.h"

namespace ism {
namespace {

// Reservations from header counts stop here; beyond, vectors grow as lines are read,
// so a header that lies about its counts cannot make the reader allocate much.
constexpr std::uint64_t reserve_cap = 1 << 20;

void append_place(std::string& out, const MapPlace& place) {
  switch (place.kind) {
    case MapPlace::Kind::vertex:
      out += "v " + std::to_string(place.ids[0]);
      break;
    case MapPlace::Kind::edge:
      out += "e " + std::to_string(place.ids[0]) + " " + std::to_string(place.ids[1]) + " " +
             exact_decimal(place.weights[0]) + " " + exact_decimal(place.weights[1]);
      break;
    case MapPlace::Kind::face:
      out += "f " + std::to_string(place.ids[0]) + " " + exact_decimal(place.weights[0]) + " " +
             exact_decimal(place.weights[1]) + " " + exact_decimal(place.weights[2]);
      break;
  }
}

void append_mesh(std::string& out, char name, const MapMesh& mesh) {
  out += std::string("mesh ") + name + " " + hash_hex(mesh.hash) + " " + std::to_string(mesh.points.size()) + " " +
         std::to_string(mesh.triangles.size()) + "\n";
  for (const Point_3& p : mesh.points)
    out += exact_decimal(p.x()) + " " + exact_decimal(p.y()) + " " + exact_decimal(p.z()) + "\n";
  for (const Triangle& t : mesh.triangles)
    out += std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
}

// Token-level reader with located errors.
class MapReader {
 public:
  MapReader(const std::string& text, const std::string& name) : scanner_(text, '#'), name_(name) {}

  // Moves to the next non-blank line; false at the end of the file.
  bool next_line() {
    if (!scanner_.next_nonblank(line_)) return false;
    return true;
  }
  void require_line(const char* what) {
    if (!next_line()) fail(std::string("ends early: expected ") + what);
  }
  std::string_view token(const char* what) {
    std::string_view t = io::next_token(line_);
    if (t.empty()) fail(std::string("missing ") + what);
    return t;
  }
  void keyword(std::string_view expected) {
    std::string_view t = token(std::string(expected).c_str());
    if (t != expected) fail("expected '" + std::string(expected) + "', found " + io::quoted_token(t));
  }
  std::uint64_t count(const char* what, std::uint64_t limit) {
    long long value = io::parse_integer(token(what), name_, scanner_.where());
    if (value < 0 || static_cast<std::uint64_t>(value) > limit)
      fail(std::string(what) + " " + std::to_string(value) + " is out of range");
    return static_cast<std::uint64_t>(value);
  }
  std::uint32_t index(const char* what, std::uint64_t size) {
    long long value = io::parse_integer(token(what), name_, scanner_.where());
    if (value < 0 || static_cast<std::uint64_t>(value) >= size)
      fail(std::string(what) + " " + std::to_string(value) + " is out of range [0, " + std::to_string(size) + ")");
    return static_cast<std::uint32_t>(value);
  }
  double number(const char* what) { return io::parse_finite_double(token(what), name_, scanner_.where()); }
  double positive_weight() {
    double w = number("weight");
    if (!(w > 0.0)) fail("weight " + exact_decimal(w) + " is not strictly positive (places must be canonical)");
    return w;
  }
  // The rest of the line, trimmed, consumed.
  std::string rest_of_line() {
    std::string_view rest = line_;
    while (!rest.empty() && (rest.front() == ' ' || rest.front() == '\t')) rest.remove_prefix(1);
    while (!rest.empty() && (rest.back() == ' ' || rest.back() == '\t')) rest.remove_suffix(1);
    line_ = {};
    return std::string(rest);
  }
  void end_of_line() {
    if (io::has_token(line_)) fail("unexpected extra token " + io::quoted_token(io::next_token(line_)));
  }
  // Bounds a claimed element count by the bytes left, so a corrupt header cannot make
  // the reader allocate without limit (every element takes at least two bytes).
  std::uint64_t byte_bound() const { return scanner_.bytes_left() / 2 + 1; }
  // The same for elements listed on the rest of the current line (the scanner's count
  // starts after it, which would refuse a long last line).
  std::uint64_t line_bound() const { return line_.size() / 2 + 1; }

  [[noreturn]] void fail(const std::string& problem) const { throw InputError(name_, problem, scanner_.where()); }

 private:
  io::LineScanner scanner_;
  std::string name_;
  std::string_view line_;
};

MapMesh read_mesh_section(MapReader& in, const char* name) {
  in.require_line("a mesh section");
  in.keyword("mesh");
  in.keyword(name);
  std::string hash_text(in.token("hash"));
  const std::uint64_t vertices = in.count("vertex count", in.byte_bound());
  const std::uint64_t faces = in.count("face count", in.byte_bound());
  in.end_of_line();
  MapMesh mesh;
  mesh.points.reserve(std::min<std::uint64_t>(vertices, reserve_cap));
  mesh.triangles.reserve(std::min<std::uint64_t>(faces, reserve_cap));
  for (std::uint64_t i = 0; i < vertices; ++i) {
    in.require_line("a vertex");
    const double x = in.number("x"), y = in.number("y"), z = in.number("z");
    in.end_of_line();
    mesh.points.emplace_back(x, y, z);
  }
  for (std::uint64_t i = 0; i < faces; ++i) {
    in.require_line("a face");
    Triangle t{};
    for (Index& corner : t) corner = in.index("corner", vertices);
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) in.fail("face repeats a corner");
    in.end_of_line();
    mesh.triangles.push_back(t);
  }
  mesh.hash = mesh_hash(mesh.points, mesh.triangles);
  if (hash_text != hash_hex(mesh.hash))
    in.fail(std::string("mesh ") + name + " hash " + hash_text + " does not match its content (" +
            hash_hex(mesh.hash) + ")");
  return mesh;
}

MapPlace read_place(MapReader& in, const MapMesh& mesh) {
  std::string_view kind = in.token("place kind");
  if (kind == "v") return MapPlace::vertex(in.index("vertex", mesh.points.size()));
  if (kind == "e") {
    const std::uint32_t v0 = in.index("vertex", mesh.points.size());
    const std::uint32_t v1 = in.index("vertex", mesh.points.size());
    if (v0 == v1) in.fail("edge place names one vertex twice");
    const double w0 = in.positive_weight();
    const double w1 = in.positive_weight();
    return MapPlace::edge(v0, v1, w0, w1);
  }
  if (kind == "f") {
    const std::uint32_t f = in.index("face", mesh.triangles.size());
    const double w0 = in.positive_weight();
    const double w1 = in.positive_weight();
    const double w2 = in.positive_weight();
    return MapPlace::face(f, w0, w1, w2);
  }
  in.fail("unknown place kind '" + std::string(kind) + "' (expected v, e or f)");
}

void read_partition(MapReader& in, InterSurfaceMap& map) {
  const std::uint64_t features = in.count("feature count", in.byte_bound());
  const std::uint64_t paths = in.count("path count", in.byte_bound());
  map.partition.patches = in.count("patch count", std::max<std::uint64_t>(map.cell_count(), 1));
  in.end_of_line();
  map.has_partition = true;
  for (std::uint64_t i = 0; i < features; ++i) {
    in.require_line("a feature");
    in.keyword("feature");
    map.partition.feature_nodes.push_back(in.index("feature node", map.nodes.size()));
    in.end_of_line();
  }
  for (std::uint64_t i = 0; i < paths; ++i) {
    in.require_line("a path");
    in.keyword("path");
    MapPartition::Path path;
    path.from = in.index("path start feature", features);
    path.to = in.index("path end feature", features);
    const std::uint64_t length = in.count("path length", in.line_bound());
    if (length < 2) in.fail("a path needs at least two nodes");
    for (std::uint64_t k = 0; k < length; ++k) path.nodes.push_back(in.index("path node", map.nodes.size()));
    in.end_of_line();
    map.partition.paths.push_back(std::move(path));
  }
  in.require_line("the patch line");
  in.keyword("patch");
  map.partition.cell_patch.reserve(map.cell_count());
  for (std::size_t c = 0; c < map.cell_count(); ++c)
    map.partition.cell_patch.push_back(in.index("cell patch", map.partition.patches));
  in.end_of_line();
}

}  // namespace

std::string stored_options(const std::string& options_json) {
  // '#' starts a comment in the text form; inside JSON it can only be in a string, where
  // the escape \u0023 means the same character.
  std::string options = options_json.empty() ? std::string("{}") : options_json;
  for (std::size_t at = options.find('#'); at != std::string::npos; at = options.find('#', at))
    options.replace(at, 1, "\\u0023");
  return options;
}

std::string format_map(const InterSurfaceMap& map) {
  std::string out;
  out.reserve(64 * (map.nodes.size() + map.cell_count() + map.mesh_a.points.size() + map.mesh_b.points.size()));
  out += "ismap 1\n";
  out += "options " + stored_options(map.options_json) + "\n";
  append_mesh(out, 'a', map.mesh_a);
  append_mesh(out, 'b', map.mesh_b);
  out += "nodes " + std::to_string(map.nodes.size()) + "\n";
  for (const MapNode& node : map.nodes) {
    append_place(out, node.on_a);
    out += ' ';
    append_place(out, node.on_b);
    out += '\n';
  }
  out += "cells " + std::to_string(map.cell_count()) + "\n";
  for (std::size_t c = 0; c < map.cell_count(); ++c) {
    const std::uint32_t begin = map.cell_offsets[c], end = map.cell_offsets[c + 1];
    out += std::to_string(map.cell_face_a[c]) + " " + std::to_string(map.cell_face_b[c]) + " " +
           std::to_string(end - begin);
    for (std::uint32_t k = begin; k < end; ++k) out += " " + std::to_string(map.cell_nodes[k]);
    out += '\n';
  }
  if (map.has_partition) {
    const MapPartition& p = map.partition;
    out += "partition " + std::to_string(p.feature_nodes.size()) + " " + std::to_string(p.paths.size()) + " " +
           std::to_string(p.patches) + "\n";
    for (std::uint32_t node : p.feature_nodes) out += "feature " + std::to_string(node) + "\n";
    for (const MapPartition::Path& path : p.paths) {
      out += "path " + std::to_string(path.from) + " " + std::to_string(path.to) + " " +
             std::to_string(path.nodes.size());
      for (std::uint32_t node : path.nodes) out += " " + std::to_string(node);
      out += '\n';
    }
    out += "patch";
    for (std::uint32_t patch : p.cell_patch) out += " " + std::to_string(patch);
    out += '\n';
  }
  out += "end\n";
  return out;
}

void write_map(const std::string& path, const InterSurfaceMap& map) {
  const bool binary = path.size() >= 7 && path.compare(path.size() - 7, 7, ".ismapb") == 0;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path, "cannot be opened for writing");
  out << (binary ? format_map_binary(map) : format_map(map));
  out.flush();
  if (!out) throw InputError(path, "write error");
}

InterSurfaceMap parse_map(const std::string& text, const std::string& name) {
  io::reject_binary_bytes(text, name);
  MapReader in(text, name);
  if (!in.next_line()) throw InputError(name, "is empty (expected 'ismap 1')");
  in.keyword("ismap");
  const std::uint64_t version = in.count("version", std::numeric_limits<std::uint32_t>::max());
  if (version != 1) in.fail("map format version " + std::to_string(version) + " is not supported (this is version 1)");
  in.end_of_line();
  InterSurfaceMap map;
  in.require_line("the options line");
  in.keyword("options");
  map.options_json = in.rest_of_line();
  map.mesh_a = read_mesh_section(in, "a");
  map.mesh_b = read_mesh_section(in, "b");

  in.require_line("the nodes section");
  in.keyword("nodes");
  const std::uint64_t nodes = in.count("node count", in.byte_bound());
  in.end_of_line();
  map.nodes.reserve(std::min<std::uint64_t>(nodes, reserve_cap));
  for (std::uint64_t i = 0; i < nodes; ++i) {
    in.require_line("a node");
    MapNode node;
    node.on_a = read_place(in, map.mesh_a);
    node.on_b = read_place(in, map.mesh_b);
    in.end_of_line();
    map.nodes.push_back(node);
  }

  in.require_line("the cells section");
  in.keyword("cells");
  const std::uint64_t cells = in.count("cell count", in.byte_bound());
  in.end_of_line();
  map.cell_face_a.reserve(std::min<std::uint64_t>(cells, reserve_cap));
  map.cell_face_b.reserve(std::min<std::uint64_t>(cells, reserve_cap));
  map.cell_offsets.reserve(std::min<std::uint64_t>(cells, reserve_cap) + 1);
  std::vector<std::uint32_t> cell;
  for (std::uint64_t c = 0; c < cells; ++c) {
    in.require_line("a cell");
    const std::uint32_t face_a = in.index("face of A", map.mesh_a.triangles.size());
    const std::uint32_t face_b = in.index("face of B", map.mesh_b.triangles.size());
    const std::uint64_t size = in.count("cell size", in.line_bound());
    if (size < 3) in.fail("a cell needs at least three nodes");
    cell.clear();
    for (std::uint64_t k = 0; k < size; ++k) cell.push_back(in.index("cell node", nodes));
    in.end_of_line();
    map.add_cell(face_a, face_b, cell);
  }

  in.require_line("'partition' or 'end'");
  std::string_view word = in.token("section");
  if (word == "partition") {
    read_partition(in, map);
    in.require_line("'end'");
    in.keyword("end");
  } else if (word != "end") {
    in.fail("expected 'partition' or 'end', found " + io::quoted_token(word));
  }
  in.end_of_line();
  if (in.next_line()) in.fail("content after 'end'");
  return map;
}

InterSurfaceMap read_map(const std::string& path) {
  const std::string bytes = io::read_file(path, "map file");
  return is_binary_map(bytes) ? parse_map_binary(bytes, path) : parse_map(bytes, path);
}

}  // namespace ism
