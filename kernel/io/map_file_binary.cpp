#include "kernel/io/map_file_binary.h"

#include <cmath>
#include <cstring>
#include <limits>

#include "kernel/error.h"
#include "kernel/io/map_file.h"
#include "kernel/io/write_mesh.h"
#include "kernel/mesh_hash.h"

namespace ism {
namespace {

constexpr std::size_t magic_size = sizeof(binary_map_magic) - 1;
// An edge place whose w0 is the double 1.0 - w1, or a face place whose w2 is the double
// (1.0 - w0) - w1 (most of the builder's places: exact weights summing to one, each
// rounded), omits that weight; the reader recomputes it with the same IEEE operations.
enum PlaceTag : unsigned char { tag_vertex = 0, tag_edge = 1, tag_face = 2, tag_edge_unit = 3, tag_face_unit = 4 };
enum SectionTag : unsigned char { tag_end = 0, tag_partition = 1 };

class ByteWriter {
 public:
  void varint(std::uint64_t v) {
    while (v >= 0x80) {
      out_.push_back(static_cast<char>((v & 0x7f) | 0x80));
      v >>= 7;
    }
    out_.push_back(static_cast<char>(v));
  }
  // v as a signed difference from `previous` (zigzag), then previous = v: indices that
  // follow each other closely (a cell's nodes, consecutive cells' faces) take one byte.
  void delta(std::uint64_t v, std::uint64_t& previous) {
    const std::int64_t d = static_cast<std::int64_t>(v - previous);
    varint((static_cast<std::uint64_t>(d) << 1) ^ static_cast<std::uint64_t>(d >> 63));
    previous = v;
  }
  void byte(unsigned char b) { out_.push_back(static_cast<char>(b)); }
  void real(double x) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    for (int k = 0; k < 8; ++k) out_.push_back(static_cast<char>((bits >> (8 * k)) & 0xff));
  }
  void text(const std::string& s) {
    varint(s.size());
    out_ += s;
  }
  void raw(const char* data, std::size_t n) { out_.append(data, n); }
  std::string& str() { return out_; }

 private:
  std::string out_;
};

class ByteReader {
 public:
  ByteReader(const std::string& bytes, const std::string& name) : bytes_(bytes), name_(name) {}

  std::uint64_t varint(const char* what) {
    std::uint64_t v = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      const unsigned char b = byte(what);
      if (shift == 63 && (b & 0x7e) != 0) fail(std::string(what) + " overflows 64 bits");
      v |= static_cast<std::uint64_t>(b & 0x7f) << shift;
      if ((b & 0x80) == 0) return v;
    }
    fail(std::string(what) + " is not a valid varint");
  }
  // The inverse of ByteWriter::delta, checked against [0, size).
  std::uint32_t delta_index(const char* what, std::uint64_t size, std::uint64_t& previous) {
    const std::uint64_t z = varint(what);
    const std::uint64_t v = previous + static_cast<std::uint64_t>(static_cast<std::int64_t>(z >> 1) ^ -static_cast<std::int64_t>(z & 1));
    if (v >= size) fail(std::string(what) + " " + std::to_string(static_cast<std::int64_t>(v)) + " is out of range [0, " + std::to_string(size) + ")");
    previous = v;
    return static_cast<std::uint32_t>(v);
  }
  unsigned char byte(const char* what) {
    if (at_ >= bytes_.size()) fail(std::string("ends early: expected ") + what);
    return static_cast<unsigned char>(bytes_[at_++]);
  }
  double real(const char* what) {
    if (bytes_.size() - at_ < 8) fail(std::string("ends early: expected ") + what);
    std::uint64_t bits = 0;
    for (int k = 0; k < 8; ++k) bits |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes_[at_ + k])) << (8 * k);
    at_ += 8;
    double x;
    std::memcpy(&x, &bits, sizeof x);
    if (!std::isfinite(x)) fail(std::string(what) + " is not finite");
    return x;
  }
  std::string text(const char* what) {
    const std::uint64_t n = count(what, bytes_.size() - at_);
    std::string s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  std::uint64_t count(const char* what, std::uint64_t limit) {
    const std::uint64_t v = varint(what);
    if (v > limit) fail(std::string(what) + " " + std::to_string(v) + " is out of range");
    return v;
  }
  std::uint32_t index(const char* what, std::uint64_t size) {
    const std::uint64_t v = varint(what);
    if (v >= size) fail(std::string(what) + " " + std::to_string(v) + " is out of range [0, " + std::to_string(size) + ")");
    return static_cast<std::uint32_t>(v);
  }
  double positive_weight() { return positive(real("weight")); }
  double positive(double w) const {
    if (!(w > 0.0)) fail("weight " + exact_decimal(w) + " is not strictly positive (places must be canonical)");
    return w;
  }
  // A bound on how many elements of at least `bytes_each` bytes can still follow, so
  // that a corrupt count cannot make the reader allocate without limit.
  std::uint64_t bound(std::uint64_t bytes_each) const { return (bytes_.size() - at_) / bytes_each; }
  bool at_end() const { return at_ == bytes_.size(); }
  void skip(std::size_t n) { at_ += n; }

  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(name_, problem, "byte " + std::to_string(at_));
  }

 private:
  const std::string& bytes_;
  const std::string& name_;
  std::size_t at_ = 0;
};

// Place ids are written as differences from the previous place's on the same mesh
// (`previous`), an edge's second vertex from its first.
void write_place(ByteWriter& out, const MapPlace& p, std::uint64_t& previous) {
  switch (p.kind) {
    case MapPlace::Kind::vertex:
      out.byte(tag_vertex);
      out.delta(p.ids[0], previous);
      break;
    case MapPlace::Kind::edge: {
      const bool unit = p.weights[0] == 1.0 - p.weights[1];
      out.byte(unit ? tag_edge_unit : tag_edge);
      out.delta(p.ids[0], previous);
      std::uint64_t first = p.ids[0];
      out.delta(p.ids[1], first);
      if (!unit) out.real(p.weights[0]);
      out.real(p.weights[1]);
      break;
    }
    case MapPlace::Kind::face: {
      const bool unit = p.weights[2] == (1.0 - p.weights[0]) - p.weights[1];
      out.byte(unit ? tag_face_unit : tag_face);
      out.delta(p.ids[0], previous);
      out.real(p.weights[0]);
      out.real(p.weights[1]);
      if (!unit) out.real(p.weights[2]);
      break;
    }
  }
}

MapPlace read_place(ByteReader& in, const MapMesh& mesh, std::uint64_t& previous) {
  const unsigned char tag = in.byte("a place kind");
  if (tag == tag_vertex) return MapPlace::vertex(in.delta_index("vertex", mesh.points.size(), previous));
  if (tag == tag_edge || tag == tag_edge_unit) {
    const std::uint32_t v0 = in.delta_index("vertex", mesh.points.size(), previous);
    std::uint64_t first = v0;
    const std::uint32_t v1 = in.delta_index("vertex", mesh.points.size(), first);
    if (v0 == v1) in.fail("edge place names one vertex twice");
    const double w0 = tag == tag_edge ? in.positive_weight() : 0.0, w1 = in.positive_weight();
    return MapPlace::edge(v0, v1, tag == tag_edge ? w0 : in.positive(1.0 - w1), w1);
  }
  if (tag == tag_face || tag == tag_face_unit) {
    const std::uint32_t f = in.delta_index("face", mesh.triangles.size(), previous);
    const double w0 = in.positive_weight(), w1 = in.positive_weight();
    const double w2 = tag == tag_face ? in.positive_weight() : in.positive((1.0 - w0) - w1);
    return MapPlace::face(f, w0, w1, w2);
  }
  in.fail("unknown place kind " + std::to_string(tag) + " (expected 0 to 4)");
}

void write_mesh(ByteWriter& out, const MapMesh& mesh) {
  for (int k = 0; k < 8; ++k) out.byte(static_cast<unsigned char>((mesh.hash >> (8 * k)) & 0xff));
  out.varint(mesh.points.size());
  out.varint(mesh.triangles.size());
  for (const Point_3& p : mesh.points)
    for (int c = 0; c < 3; ++c) out.real(p[c]);
  for (const Triangle& t : mesh.triangles)
    for (Index v : t) out.varint(v);
}

MapMesh read_mesh(ByteReader& in, const char* name) {
  std::uint64_t hash = 0;
  for (int k = 0; k < 8; ++k) hash |= static_cast<std::uint64_t>(in.byte("a mesh hash")) << (8 * k);
  const std::uint64_t vertices = in.count("vertex count", in.bound(24));
  const std::uint64_t faces = in.count("face count", in.bound(3));
  MapMesh mesh;
  mesh.points.reserve(vertices);
  mesh.triangles.reserve(faces);
  for (std::uint64_t i = 0; i < vertices; ++i) {
    const double x = in.real("x"), y = in.real("y"), z = in.real("z");
    mesh.points.emplace_back(x, y, z);
  }
  for (std::uint64_t i = 0; i < faces; ++i) {
    Triangle t{};
    for (Index& corner : t) corner = in.index("corner", vertices);
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) in.fail("face repeats a corner");
    mesh.triangles.push_back(t);
  }
  mesh.hash = mesh_hash(mesh.points, mesh.triangles);
  if (hash != mesh.hash)
    in.fail(std::string("mesh ") + name + " hash " + hash_hex(hash) + " does not match its content (" +
            hash_hex(mesh.hash) + ")");
  return mesh;
}

}  // namespace

bool is_binary_map(const std::string& bytes) { return bytes.compare(0, magic_size, binary_map_magic) == 0; }

std::string format_map_binary(const InterSurfaceMap& map) {
  ByteWriter out;
  out.raw(binary_map_magic, magic_size);
  out.text(stored_options(map.options_json));
  write_mesh(out, map.mesh_a);
  write_mesh(out, map.mesh_b);
  out.varint(map.nodes.size());
  std::uint64_t id_a = 0, id_b = 0;
  for (const MapNode& node : map.nodes) {
    write_place(out, node.on_a, id_a);
    write_place(out, node.on_b, id_b);
  }
  out.varint(map.cell_count());
  std::uint64_t face_a = 0, face_b = 0, node = 0;
  for (std::size_t c = 0; c < map.cell_count(); ++c) {
    const std::uint32_t begin = map.cell_offsets[c], end = map.cell_offsets[c + 1];
    out.delta(map.cell_face_a[c], face_a);
    out.delta(map.cell_face_b[c], face_b);
    out.varint(end - begin);
    for (std::uint32_t k = begin; k < end; ++k) out.delta(map.cell_nodes[k], node);
  }
  if (map.has_partition) {
    const MapPartition& p = map.partition;
    out.byte(tag_partition);
    out.varint(p.feature_nodes.size());
    out.varint(p.paths.size());
    out.varint(p.patches);
    for (std::uint32_t node : p.feature_nodes) out.varint(node);
    for (const MapPartition::Path& path : p.paths) {
      out.varint(path.from);
      out.varint(path.to);
      out.varint(path.nodes.size());
      for (std::uint32_t n : path.nodes) out.delta(n, node);
    }
    for (std::uint32_t patch : p.cell_patch) out.varint(patch);
  }
  out.byte(tag_end);
  return std::move(out.str());
}

InterSurfaceMap parse_map_binary(const std::string& bytes, const std::string& name) {
  ByteReader in(bytes, name);
  if (!is_binary_map(bytes)) in.fail("is not a binary map file (expected the 'ismapb' magic, version 1)");
  in.skip(magic_size);
  InterSurfaceMap map;
  map.options_json = in.text("the options");
  for (char c : map.options_json)
    if (c == '#' || static_cast<unsigned char>(c) < 0x20) in.fail("the options hold a character the text form cannot");
  map.mesh_a = read_mesh(in, "a");
  map.mesh_b = read_mesh(in, "b");
  const std::uint64_t nodes = in.count("node count", in.bound(4));
  map.nodes.reserve(nodes);
  std::uint64_t id_a = 0, id_b = 0;
  for (std::uint64_t i = 0; i < nodes; ++i) {
    MapNode node;
    node.on_a = read_place(in, map.mesh_a, id_a);
    node.on_b = read_place(in, map.mesh_b, id_b);
    map.nodes.push_back(node);
  }
  const std::uint64_t cells = in.count("cell count", in.bound(6));
  map.cell_face_a.reserve(cells);
  map.cell_face_b.reserve(cells);
  map.cell_offsets.reserve(cells + 1);
  std::vector<std::uint32_t> cell;
  std::uint64_t previous_a = 0, previous_b = 0, node = 0;
  for (std::uint64_t c = 0; c < cells; ++c) {
    const std::uint32_t face_a = in.delta_index("face of A", map.mesh_a.triangles.size(), previous_a);
    const std::uint32_t face_b = in.delta_index("face of B", map.mesh_b.triangles.size(), previous_b);
    const std::uint64_t size = in.count("cell size", in.bound(1));
    if (size < 3) in.fail("a cell needs at least three nodes");
    cell.clear();
    for (std::uint64_t k = 0; k < size; ++k) cell.push_back(in.delta_index("cell node", nodes, node));
    map.add_cell(face_a, face_b, cell);
  }
  const unsigned char section = in.byte("a partition or the end");
  if (section == tag_partition) {
    MapPartition& p = map.partition;
    map.has_partition = true;
    const std::uint64_t features = in.count("feature count", in.bound(1));
    const std::uint64_t paths = in.count("path count", in.bound(3));
    p.patches = in.count("patch count", std::max<std::uint64_t>(map.cell_count(), 1));
    for (std::uint64_t i = 0; i < features; ++i) p.feature_nodes.push_back(in.index("feature node", nodes));
    for (std::uint64_t i = 0; i < paths; ++i) {
      MapPartition::Path path;
      path.from = in.index("path start feature", features);
      path.to = in.index("path end feature", features);
      const std::uint64_t length = in.count("path length", in.bound(1));
      if (length < 2) in.fail("a path needs at least two nodes");
      for (std::uint64_t k = 0; k < length; ++k) path.nodes.push_back(in.delta_index("path node", nodes, node));
      p.paths.push_back(std::move(path));
    }
    p.cell_patch.reserve(map.cell_count());
    for (std::size_t c = 0; c < map.cell_count(); ++c) p.cell_patch.push_back(in.index("cell patch", p.patches));
    if (in.byte("the end") != tag_end) in.fail("expected the end after the partition");
  } else if (section != tag_end) {
    in.fail("expected a partition or the end, found section " + std::to_string(section));
  }
  if (!in.at_end()) in.fail("content after the end");
  return map;
}

}  // namespace ism
