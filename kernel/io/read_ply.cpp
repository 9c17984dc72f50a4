// Stanford PLY 1.0 in ascii, binary_little_endian and binary_big_endian. The vertex
// element must have scalar x, y, z properties; the face element a list property
// `vertex_indices` (or `vertex_index`) of integers. Other elements and properties are
// read past and ignored.
#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <optional>
#include <vector>

#include "kernel/error.h"
#include "kernel/io/readers.h"
#include "kernel/io/soup_builder.h"
#include "kernel/io/text_scanner.h"

namespace ism::io {
namespace {

enum class Encoding { ascii, little_endian, big_endian };
enum class ScalarType { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

struct Property {
  std::string name;
  bool is_list = false;
  ScalarType count_type = ScalarType::uint8;  // lists only
  ScalarType value_type = ScalarType::float32;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
};

struct Header {
  Encoding encoding = Encoding::ascii;
  std::vector<Element> elements;
  std::size_t body_offset = 0;
  std::size_t body_line = 0;  // line number of the first body line (ascii)
};

std::optional<ScalarType> scalar_type(std::string_view name) {
  static const std::array<std::pair<std::string_view, ScalarType>, 16> names{{
      {"char", ScalarType::int8},     {"int8", ScalarType::int8},
      {"uchar", ScalarType::uint8},   {"uint8", ScalarType::uint8},
      {"short", ScalarType::int16},   {"int16", ScalarType::int16},
      {"ushort", ScalarType::uint16}, {"uint16", ScalarType::uint16},
      {"int", ScalarType::int32},     {"int32", ScalarType::int32},
      {"uint", ScalarType::uint32},   {"uint32", ScalarType::uint32},
      {"float", ScalarType::float32}, {"float32", ScalarType::float32},
      {"double", ScalarType::float64}, {"float64", ScalarType::float64},
  }};
  for (const auto& [text, type] : names) {
    if (text == name) return type;
  }
  return std::nullopt;
}

std::size_t size_of(ScalarType type) {
  switch (type) {
    case ScalarType::int8: case ScalarType::uint8: return 1;
    case ScalarType::int16: case ScalarType::uint16: return 2;
    case ScalarType::int32: case ScalarType::uint32: case ScalarType::float32: return 4;
    case ScalarType::float64: return 8;
  }
  return 0;
}

bool is_integer(ScalarType type) { return type != ScalarType::float32 && type != ScalarType::float64; }

ScalarType parse_type(std::string_view token, const std::string& file, const std::string& where) {
  const std::optional<ScalarType> type = scalar_type(token);
  if (!type) throw InputError(file, "unknown property type '" + std::string(token.substr(0, 32)) + "'", where);
  return *type;
}

Header parse_header(std::string_view bytes, const std::string& file) {
  const std::size_t end = bytes.find("end_header");
  if (bytes.substr(0, 3) != "ply") throw InputError(file, "not a PLY file (no 'ply' magic)");
  if (end == std::string_view::npos) throw InputError(file, "PLY header has no end_header");
  std::size_t body = bytes.find('\n', end);
  body = (body == std::string_view::npos) ? bytes.size() : body + 1;
  const std::string_view header_text = bytes.substr(0, body);
  reject_binary_bytes(header_text, file);

  Header header;
  header.body_offset = body;
  bool has_format = false;
  LineScanner lines(header_text, '\0');
  std::string_view line;
  lines.next(line);  // "ply"
  while (lines.next_nonblank(line)) {
    const std::string where = lines.where();
    const std::string_view keyword = next_token(line);
    if (keyword == "format") {
      const std::string_view encoding = next_token(line);
      if (encoding == "ascii") header.encoding = Encoding::ascii;
      else if (encoding == "binary_little_endian") header.encoding = Encoding::little_endian;
      else if (encoding == "binary_big_endian") header.encoding = Encoding::big_endian;
      else throw InputError(file, "unknown PLY format '" + std::string(encoding.substr(0, 32)) + "'", where);
      if (next_token(line) != "1.0") throw InputError(file, "unsupported PLY version (expected 1.0)", where);
      has_format = true;
    } else if (keyword == "element") {
      Element element;
      element.name = std::string(next_token(line));
      const long long count = parse_integer(next_token(line), file, where);
      if (element.name.empty() || count < 0) throw InputError(file, "malformed element line", where);
      element.count = static_cast<std::uint64_t>(count);
      header.elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (header.elements.empty()) throw InputError(file, "property before any element", where);
      Property property;
      const std::string_view type = next_token(line);
      if (type == "list") {
        property.is_list = true;
        property.count_type = parse_type(next_token(line), file, where);
        if (!is_integer(property.count_type)) throw InputError(file, "list count type must be an integer", where);
      }
      property.value_type = parse_type(property.is_list ? next_token(line) : type, file, where);
      property.name = std::string(next_token(line));
      if (property.name.empty()) throw InputError(file, "property without a name", where);
      header.elements.back().properties.push_back(std::move(property));
    } else if (keyword == "end_header") {
      header.body_line = lines.line_number() + 1;
      break;
    } else if (keyword != "comment" && keyword != "obj_info") {
      throw InputError(file, "unknown PLY header line '" + std::string(keyword.substr(0, 32)) + "'", where);
    }
  }
  if (!has_format) throw InputError(file, "PLY header has no format line");
  return header;
}

// Where x, y, z and the face corner list sit in their elements.
struct Layout {
  std::size_t vertex_element = 0, face_element = 0;
  std::array<std::size_t, 3> xyz{};
  std::size_t corner_list = 0;
};

Layout find_layout(const Header& header, const std::string& file) {
  std::optional<std::size_t> vertex, face;
  for (std::size_t e = 0; e < header.elements.size(); ++e) {
    if (header.elements[e].name == "vertex" && !vertex) vertex = e;
    if (header.elements[e].name == "face" && !face) face = e;
  }
  if (!vertex) throw InputError(file, "PLY has no vertex element");
  if (!face) throw InputError(file, "PLY has no face element (a point cloud is not a mesh)");
  Layout layout;
  layout.vertex_element = *vertex;
  layout.face_element = *face;
  const auto& vertex_properties = header.elements[*vertex].properties;
  const std::array<const char*, 3> axes{"x", "y", "z"};
  for (std::size_t a = 0; a < 3; ++a) {
    std::optional<std::size_t> found;
    for (std::size_t p = 0; p < vertex_properties.size(); ++p) {
      if (vertex_properties[p].name == axes[a] && !vertex_properties[p].is_list) found = p;
    }
    if (!found) throw InputError(file, std::string("PLY vertex element has no scalar property '") + axes[a] + "'");
    layout.xyz[a] = *found;
  }
  const auto& face_properties = header.elements[*face].properties;
  std::optional<std::size_t> corners;
  for (std::size_t p = 0; p < face_properties.size(); ++p) {
    if (face_properties[p].is_list &&
        (face_properties[p].name == "vertex_indices" || face_properties[p].name == "vertex_index")) {
      corners = p;
    }
  }
  if (!corners) throw InputError(file, "PLY face element has no list property 'vertex_indices'");
  if (!is_integer(face_properties[*corners].value_type)) {
    throw InputError(file, "PLY face indices are not integers");
  }
  layout.corner_list = *corners;
  return layout;
}

// Reads values of the body one at a time, binary or ascii, with located errors.
class BodyReader {
 public:
  BodyReader(std::string_view body, Encoding encoding, std::size_t first_line, std::size_t offset,
             const std::string& file)
      : body_(body), encoding_(encoding), line_(first_line), offset_(offset), file_(file) {}

  double read(ScalarType type) {
    return encoding_ == Encoding::ascii ? read_ascii(type) : read_binary(type);
  }

  std::string where() const {
    if (encoding_ == Encoding::ascii) return at_line(line_);
    return "byte " + std::to_string(offset_ + position_);
  }

  std::size_t bytes_left() const { return body_.size() - position_; }
  // The fewest bytes one value of `type` takes in this encoding.
  std::size_t min_value_bytes(ScalarType type) const {
    return encoding_ == Encoding::ascii ? 1 : size_of(type);
  }

 private:
  double read_ascii(ScalarType type) {
    while (position_ < body_.size() && std::isspace(static_cast<unsigned char>(body_[position_]))) {
      if (body_[position_] == '\n') ++line_;
      ++position_;
    }
    std::size_t end = position_;
    while (end < body_.size() && !std::isspace(static_cast<unsigned char>(body_[end]))) ++end;
    const std::string_view token = body_.substr(position_, end - position_);
    if (token.empty()) throw InputError(file_, "truncated: the data ends early", where());
    position_ = end;
    if (is_integer(type)) return static_cast<double>(parse_integer(token, file_, where()));
    return parse_finite_double(token, file_, where());
  }

  double read_binary(ScalarType type) {
    const std::size_t size = size_of(type);
    if (size > bytes_left()) throw InputError(file_, "truncated: the data ends early", where());
    std::array<unsigned char, 8> raw{};
    std::memcpy(raw.data(), body_.data() + position_, size);
    position_ += size;
    if ((encoding_ == Encoding::little_endian) != host_is_little_endian()) std::reverse(raw.begin(), raw.begin() + size);
    switch (type) {
      case ScalarType::int8: return as<std::int8_t>(raw);
      case ScalarType::uint8: return as<std::uint8_t>(raw);
      case ScalarType::int16: return as<std::int16_t>(raw);
      case ScalarType::uint16: return as<std::uint16_t>(raw);
      case ScalarType::int32: return as<std::int32_t>(raw);
      case ScalarType::uint32: return as<std::uint32_t>(raw);
      case ScalarType::float32: return as<float>(raw);
      case ScalarType::float64: return as<double>(raw);
    }
    return 0.0;
  }

  template <class T>
  static double as(const std::array<unsigned char, 8>& raw) {
    T value;
    std::memcpy(&value, raw.data(), sizeof(T));
    return static_cast<double>(value);
  }

  static bool host_is_little_endian() {
    const std::uint16_t one = 1;
    unsigned char first = 0;
    std::memcpy(&first, &one, 1);
    return first == 1;
  }

  std::string_view body_;
  Encoding encoding_;
  std::size_t line_;
  std::size_t offset_;
  std::size_t position_ = 0;
  const std::string& file_;
};

// The fewest bytes one record of `element` can take, to bound header counts.
std::size_t min_record_bytes(const Element& element, Encoding encoding) {
  std::size_t bytes = 0;
  for (const Property& p : element.properties) {
    bytes += (encoding == Encoding::ascii) ? 2 : size_of(p.is_list ? p.count_type : p.value_type);
  }
  return bytes;
}

}  // namespace

TriangleSoup read_ply(std::string_view bytes, const std::string& file) {
  const Header header = parse_header(bytes, file);
  const Layout layout = find_layout(header, file);
  const std::string_view body = bytes.substr(header.body_offset);
  if (header.encoding == Encoding::ascii) reject_binary_bytes(body, file);
  for (const Element& element : header.elements) {
    // Records of no bytes carry nothing: a count of them only spins the reader.
    if (element.properties.empty() && element.count > 0)
      throw InputError(file, "element '" + element.name + "' declares " + std::to_string(element.count) +
                                 " records but has no properties");
    const std::size_t min_bytes = min_record_bytes(element, header.encoding);
    // Ascii's last value needs no separator: allow one byte less in all.
    if (min_bytes > 0 && element.count > (body.size() + 1) / min_bytes) {
      throw InputError(file, "header declares " + std::to_string(element.count) + " " + element.name +
                                 " elements but only " + std::to_string(body.size()) + " bytes follow");
    }
  }

  SoupBuilder builder(file);
  std::vector<std::pair<std::vector<long long>, std::string>> faces;
  BodyReader reader(body, header.encoding, header.body_line, header.body_offset, file);
  for (std::size_t e = 0; e < header.elements.size(); ++e) {
    const Element& element = header.elements[e];
    for (std::uint64_t r = 0; r < element.count; ++r) {
      std::array<double, 3> xyz{};
      std::vector<long long> corners;
      const std::string where = reader.where();
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const Property& property = element.properties[p];
        if (!property.is_list) {
          const double value = reader.read(property.value_type);
          if (e == layout.vertex_element) {
            for (std::size_t a = 0; a < 3; ++a) if (layout.xyz[a] == p) xyz[a] = value;
          }
          continue;
        }
        const double length = reader.read(property.count_type);
        if (length < 0) throw InputError(file, "negative list length", reader.where());
        if (length * reader.min_value_bytes(property.value_type) > reader.bytes_left() + 1) {
          throw InputError(file, "truncated: a list of " + std::to_string(static_cast<long long>(length)) +
                                     " values runs past the end of the file", reader.where());
        }
        const bool keep = (e == layout.face_element && p == layout.corner_list);
        for (long long k = 0; k < static_cast<long long>(length); ++k) {
          const double value = reader.read(property.value_type);
          if (keep) corners.push_back(static_cast<long long>(value));
        }
      }
      if (e == layout.vertex_element) builder.add_point(xyz[0], xyz[1], xyz[2], where);
      if (e == layout.face_element) faces.emplace_back(std::move(corners), where);
    }
  }
  // Elements may come in any order: check faces once every vertex is known.
  for (const auto& [corners, where] : faces) builder.add_face(corners, where);
  return builder.finish();
}

}  // namespace ism::io
