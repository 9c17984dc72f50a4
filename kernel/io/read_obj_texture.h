// The texture coordinates of an OBJ file, per triangle corner: `vt u v [w]` statements
// and the `t` of each face corner `i/t` or `i/t/n`. Per corner, not per vertex, because
// a textured mesh is cut into charts: one vertex on a seam has a texture coordinate in
// each chart it borders.
//
// Polygons are fanned from their first corner as read_mesh does (kernel/triangle_soup.h),
// so triangle j here is triangle j of the mesh read from the same file.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "kernel/triangle_soup.h"

namespace ism {

struct ObjTexture {
  std::vector<std::array<double, 2>> coordinates;  // the `vt` list, in file order
  std::vector<std::array<Index, 3>> corners;       // per triangle: its corners' `vt` indices (0-based)
};

// \throw InputError naming the file and line when a face corner has no texture index,
//        an index is out of range, or the triangles differ from `soup`'s (the mesh read
//        from the same file).
ObjTexture read_obj_texture(const std::string& path, const TriangleSoup& soup);

// The same on a file's text, `file` naming it in messages (what the fuzzer drives).
ObjTexture parse_obj_texture(std::string_view text, const std::string& file, const TriangleSoup& soup);

}  // namespace ism
