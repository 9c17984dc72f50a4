// Object File Format: a header keyword `[ST][C][N]OFF`, then `nv nf [ne]`, nv vertex
// lines (x y z, then optional normal / colour / texture values, ignored) and nf face
// lines (`k i1 ... ik`, then an optional colour, ignored). `#` starts a comment.
#include <regex>
#include <vector>

#include "kernel/error.h"
#include "kernel/io/readers.h"
#include "kernel/io/soup_builder.h"
#include "kernel/io/text_scanner.h"

namespace ism::io {
namespace {

// Smallest possible text of one vertex ("0 0 0\n") and one face ("3 0 1 2\n"):
// a header claiming more elements than the remaining bytes can hold is rejected
// before anything is allocated.
constexpr std::size_t min_vertex_bytes = 6;
constexpr std::size_t min_face_bytes = 8;

long long parse_count(std::string_view token, const char* what, const std::string& file,
                      const std::string& where) {
  if (token.empty()) {
    throw InputError(file, std::string("header lacks the number of ") + what, where);
  }
  const long long count = parse_integer(token, file, where);
  if (count < 0) throw InputError(file, std::string("negative number of ") + what, where);
  return count;
}

void check_room(long long count, std::size_t min_bytes, std::size_t bytes_left, const char* what,
                const std::string& file, const std::string& where) {
  if (static_cast<unsigned long long>(count) > bytes_left / min_bytes) {
    throw InputError(file, "header declares " + std::to_string(count) + " " + what +
                               " but only " + std::to_string(bytes_left) + " bytes follow",
                     where);
  }
}

}  // namespace

TriangleSoup read_off(std::string_view text, const std::string& file) {
  reject_binary_bytes(text, file);
  LineScanner lines(text, '#');
  std::string_view line;
  if (!lines.next_nonblank(line)) throw InputError(file, "no OFF header");
  const std::string keyword(next_token(line));
  static const std::regex off_keyword("(ST)?C?N?(4)?(n)?OFF");
  std::smatch parts;
  if (!std::regex_match(keyword, parts, off_keyword)) {
    throw InputError(file, "not an OFF file: header is '" + keyword.substr(0, 32) + "'", lines.where());
  }
  if (parts[2].matched || parts[3].matched) {
    throw InputError(file, "OFF variant '" + keyword + "' (not three-dimensional) is not supported", lines.where());
  }
  std::string_view peek = line;
  if (next_token(peek) == "BINARY") throw InputError(file, "binary OFF is not supported", lines.where());
  // The counts may follow the keyword on the same line or stand on the next one.
  if (!has_token(line) && !lines.next_nonblank(line)) {
    throw InputError(file, "header lacks the vertex and face counts", lines.where());
  }
  const std::string header_where = lines.where();
  const long long vertex_count = parse_count(next_token(line), "vertices", file, header_where);
  const long long face_count = parse_count(next_token(line), "faces", file, header_where);
  check_room(vertex_count, min_vertex_bytes, lines.bytes_left(), "vertices", file, header_where);
  check_room(face_count, min_face_bytes, lines.bytes_left(), "faces", file, header_where);

  SoupBuilder builder(file);
  for (long long v = 0; v < vertex_count; ++v) {
    if (!lines.next_nonblank(line)) {
      throw InputError(file, "truncated: " + std::to_string(vertex_count) + " vertices declared, " +
                                 std::to_string(v) + " present", lines.where());
    }
    const std::string where = lines.where();
    const double x = parse_finite_double(next_token(line), file, where);
    const double y = parse_finite_double(next_token(line), file, where);
    const double z = parse_finite_double(next_token(line), file, where);
    builder.add_point(x, y, z, where);
  }
  std::vector<long long> corners;
  for (long long f = 0; f < face_count; ++f) {
    if (!lines.next_nonblank(line)) {
      throw InputError(file, "truncated: " + std::to_string(face_count) + " faces declared, " +
                                 std::to_string(f) + " present", lines.where());
    }
    const std::string where = lines.where();
    const long long size = parse_integer(next_token(line), file, where);
    if (size < 0 || static_cast<unsigned long long>(size) > line.size()) {
      throw InputError(file, "face " + std::to_string(f) + " claims " + std::to_string(size) +
                                 " corners, more than the line holds", where);
    }
    corners.clear();
    for (long long k = 0; k < size; ++k) {
      const std::string_view token = next_token(line);
      if (token.empty()) {
        throw InputError(file, "face " + std::to_string(f) + " lists fewer than its " +
                                   std::to_string(size) + " corners", where);
      }
      corners.push_back(parse_integer(token, file, where));
    }
    builder.add_face(corners, where);  // anything after the corners is a colour
  }
  return builder.finish();
}

}  // namespace ism::io
