// Reading meshes from OBJ, OFF, PLY (ascii, binary little and big endian) and STL
// (ascii and binary) into a TriangleSoup, keeping the file's vertex order.
//
// Every problem with the file is an InputError naming the file, what is wrong and
// where (line or byte offset): missing or empty files, truncated data, binary bytes
// in a text format, NaN/Inf coordinates, indices out of range (or 0 in OBJ), faces
// with fewer than three distinct corners, element counts in a header that the file
// cannot possibly hold (checked before anything is allocated), a PLY vertex element
// without x/y/z. No reader ever modifies its input.
//
// Format notes: OBJ negative indices count back from the last vertex read so far;
// STL stores no shared vertices, so corners with bit-identical coordinates are merged
// in order of first appearance.
#pragma once

#include <string>

#include "kernel/triangle_soup.h"

namespace ism {

enum class MeshFormat { obj, off, ply, stl };

// The format named by the file's extension (case-insensitive); InputError otherwise.
MeshFormat mesh_format_from_path(const std::string& path);

// Reads `path` in the format its extension names.
TriangleSoup read_triangle_soup(const std::string& path);

// Reads `bytes` as `format`; `name` is the file name used in error messages.
TriangleSoup parse_triangle_soup(const std::string& bytes, MeshFormat format,
                                 const std::string& name);

}  // namespace ism
