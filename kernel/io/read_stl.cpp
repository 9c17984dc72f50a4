// STL, binary (80-byte header, uint32 count, 50 bytes per triangle) or ascii
// (`solid ... facet normal ... outer loop vertex x y z ×3 endloop endfacet ... endsolid`).
// STL stores every triangle's corners separately: corners with identical coordinates
// are merged into one vertex, numbered in order of first appearance, so the result is
// deterministic and the file's order is kept as far as the format has one.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <vector>

#include "kernel/error.h"
#include "kernel/io/readers.h"
#include "kernel/io/soup_builder.h"
#include "kernel/io/text_scanner.h"

namespace ism::io {
namespace {

constexpr std::size_t binary_header_bytes = 84;
constexpr std::size_t binary_triangle_bytes = 50;

// Merges corners by exact coordinate equality (std::map's < treats -0.0 and 0.0 as
// one point, which they are).
class CornerMerger {
 public:
  explicit CornerMerger(SoupBuilder& builder) : builder_(builder) {}

  long long index_of(const std::array<double, 3>& p, const std::string& where) {
    // NaN compares false both ways, so the map would merge it with any corner: refuse
    // it before looking it up.
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      builder_.add_point(p[0], p[1], p[2], where);  // throws the reader's non-finite error
    const auto [it, inserted] = index_.try_emplace(p, static_cast<long long>(builder_.point_count()));
    if (inserted) builder_.add_point(p[0], p[1], p[2], where);
    return it->second;
  }

 private:
  SoupBuilder& builder_;
  std::map<std::array<double, 3>, long long> index_;
};

float little_endian_float(const char* data) {
  std::array<unsigned char, 4> raw{};
  std::memcpy(raw.data(), data, 4);
  const std::uint32_t bits = std::uint32_t{raw[0]} | std::uint32_t{raw[1]} << 8 |
                             std::uint32_t{raw[2]} << 16 | std::uint32_t{raw[3]} << 24;
  float value;
  std::memcpy(&value, &bits, 4);
  return value;
}

TriangleSoup read_binary_stl(std::string_view bytes, std::uint64_t count, const std::string& file) {
  SoupBuilder builder(file);
  CornerMerger merger(builder);
  std::vector<long long> corners(3);
  for (std::uint64_t t = 0; t < count; ++t) {
    const std::size_t record = binary_header_bytes + t * binary_triangle_bytes;
    const std::string where = "triangle " + std::to_string(t) + " at byte " + std::to_string(record);
    for (std::size_t c = 0; c < 3; ++c) {
      const char* xyz = bytes.data() + record + 12 + 12 * c;  // skip the facet normal
      const std::array<double, 3> p{little_endian_float(xyz), little_endian_float(xyz + 4),
                                    little_endian_float(xyz + 8)};
      corners[c] = merger.index_of(p, where);
    }
    builder.add_face(corners, where);
  }
  return builder.finish();
}

TriangleSoup read_ascii_stl(std::string_view text, const std::string& file) {
  reject_binary_bytes(text, file);
  SoupBuilder builder(file);
  CornerMerger merger(builder);
  LineScanner lines(text, '\0');
  std::string_view line;
  std::vector<long long> corners;
  bool in_facet = false;
  std::string facet_where;
  while (lines.next_nonblank(line)) {
    const std::string_view keyword = next_token(line);
    if (keyword == "facet") {
      if (in_facet) throw InputError(file, "facet without endfacet", facet_where);
      in_facet = true;
      facet_where = lines.where();
      corners.clear();
    } else if (keyword == "vertex") {
      if (!in_facet) throw InputError(file, "vertex outside a facet", lines.where());
      const std::string where = lines.where();
      std::array<double, 3> p{};
      for (double& x : p) x = parse_finite_double(next_token(line), file, where);
      corners.push_back(merger.index_of(p, where));
    } else if (keyword == "endfacet") {
      if (!in_facet) throw InputError(file, "endfacet without facet", lines.where());
      if (corners.size() != 3) {
        throw InputError(file, "facet has " + std::to_string(corners.size()) + " vertices, STL needs 3",
                         facet_where);
      }
      builder.add_face(corners, facet_where);
      in_facet = false;
    }
  }
  if (in_facet) throw InputError(file, "truncated: facet without endfacet", facet_where);
  return builder.finish();
}

}  // namespace

TriangleSoup read_stl(std::string_view bytes, const std::string& file) {
  if (bytes.size() >= binary_header_bytes) {
    std::array<unsigned char, 4> raw{};
    std::memcpy(raw.data(), bytes.data() + 80, 4);
    const std::uint64_t count = std::uint64_t{raw[0]} | std::uint64_t{raw[1]} << 8 |
                                std::uint64_t{raw[2]} << 16 | std::uint64_t{raw[3]} << 24;
    if (binary_header_bytes + count * binary_triangle_bytes == bytes.size()) {
      return read_binary_stl(bytes, count, file);
    }
  }
  // Binary files may also start with "solid", so the size test above comes first.
  std::string_view rest = bytes;
  if (next_token(rest) == "solid") return read_ascii_stl(bytes, file);
  if (bytes.size() >= binary_header_bytes) {
    throw InputError(file, "binary STL size mismatch: the header's triangle count does not match the " +
                               std::to_string(bytes.size()) + " bytes of the file");
  }
  throw InputError(file, "not an STL file (too short for binary, no 'solid' keyword)");
}

}  // namespace ism::io
