// Wavefront OBJ: `v x y z [w | r g b]` and `f` (also `fo`) statements with corners
// `i`, `i/t`, `i//n` or `i/t/n`; every other statement (vt, vn, g, o, s, usemtl,
// mtllib, l, ...) carries nothing ISM uses and is skipped.
#include <cstddef>
#include <string>
#include <vector>

#include "kernel/error.h"
#include "kernel/io/readers.h"
#include "kernel/io/soup_builder.h"
#include "kernel/io/text_scanner.h"

namespace ism::io {
namespace {

// Faces read so far, their corners 0-based and still to be range-checked, in one array
// (a vector per face cost an allocation each).
struct PendingFaces {
  std::vector<long long> corners;
  std::vector<std::size_t> end, line;  // per face: its corners end here; its line
};

// OBJ indices are 1-based; negative ones count back from the last vertex read so far.
long long resolve_obj_index(std::string_view corner, std::size_t vertices_so_far,
                            const std::string& file, const std::string& where) {
  const std::string_view index_text = corner.substr(0, corner.find('/'));
  const long long index = parse_integer(index_text, file, where);
  if (index == 0) throw InputError(file, "vertex index 0 (OBJ indices start at 1)", where);
  if (index > 0) return index - 1;
  const long long resolved = static_cast<long long>(vertices_so_far) + index;
  if (resolved < 0) {
    throw InputError(file, "relative vertex index " + std::to_string(index) + " reaches before the first vertex (only " +
                               std::to_string(vertices_so_far) + " read so far)", where);
  }
  return resolved;
}

}  // namespace

TriangleSoup read_obj(std::string_view text, const std::string& file) {
  reject_binary_bytes(text, file);
  SoupBuilder builder(file);
  PendingFaces faces;
  LineScanner lines(text, '#');
  std::string_view line;
  while (lines.next_nonblank(line)) {
    const std::string_view keyword = next_token(line);
    if (keyword == "v") {
      const std::string where = lines.where();
      const double x = parse_finite_double(next_token(line), file, where);
      const double y = parse_finite_double(next_token(line), file, where);
      const double z = parse_finite_double(next_token(line), file, where);
      builder.add_point(x, y, z, where);
    } else if (keyword == "f" || keyword == "fo") {
      const std::string where = lines.where();
      while (has_token(line))
        faces.corners.push_back(resolve_obj_index(next_token(line), builder.point_count(), file, where));
      faces.end.push_back(faces.corners.size());
      faces.line.push_back(lines.line_number());
    }
  }
  // Positive indices may name vertices defined later in the file, so faces are
  // range-checked only once every vertex is known.
  std::vector<long long> corners;
  for (std::size_t f = 0; f < faces.end.size(); ++f) {
    corners.assign(faces.corners.begin() + static_cast<std::ptrdiff_t>(f == 0 ? 0 : faces.end[f - 1]),
                   faces.corners.begin() + static_cast<std::ptrdiff_t>(faces.end[f]));
    builder.add_face(corners, at_line(faces.line[f]));
  }
  return builder.finish();
}

}  // namespace ism::io
