// Writing meshes as OBJ with round-trip exact coordinates: every double is written in
// its shortest form that reads back to the same double, so a written file read again
// gives bit-identical points, and the same mesh always gives the same bytes.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "kernel/kernels.h"
#include "kernel/triangle_soup.h"

namespace ism {

// The shortest decimal text that reads back as exactly `x`.
std::string exact_decimal(double x);

// Writes `points` and 0-based `triangles` to `path` (1-based in the file), after the
// comment lines of `header` (each prefixed with "# "). \throw InputError when the file
// cannot be written.
void write_obj(const std::string& path, const std::vector<Point_3>& points, const std::vector<Triangle>& triangles,
               const std::vector<std::string>& header = {});

// write_obj for polygon faces of any size (e.g. a quad remesh), 0-based corners.
void write_obj_polygons(const std::string& path, const std::vector<Point_3>& points,
                        const std::vector<std::vector<Index>>& faces, const std::vector<std::string>& header = {});

// write_obj with texture coordinates per triangle corner (`vt` lines, faces `f v/t`),
// the form textured meshes take when their charts have seams.
void write_obj_textured(const std::string& path, const std::vector<Point_3>& points,
                        const std::vector<Triangle>& triangles, const std::vector<std::array<double, 2>>& coordinates,
                        const std::vector<std::array<Index, 3>>& corners, const std::vector<std::string>& header = {});

// Optional per-vertex attributes of an OBJ file, each empty or one entry per vertex:
// normals as `vn`, texture coordinates as `vt` (faces then read `f v/vt/vn`), colours
// as the common `v x y z r g b` extension (values in [0, 1]).
struct ObjAttributes {
  std::vector<std::array<double, 3>> normals;
  std::vector<std::array<double, 2>> uvs;
  std::vector<std::array<double, 3>> colors;
};

// write_obj with attributes. \pre every non-empty attribute has one entry per point.
void write_obj(const std::string& path, const std::vector<Point_3>& points, const std::vector<Triangle>& triangles,
               const ObjAttributes& attributes, const std::vector<std::string>& header = {});

// Writes an ascii PLY with `points` (doubles as exact_decimal) and 0-based `triangles`,
// plus one integer face property per entry of `face_ints` (name, one value per
// triangle), e.g. {"patch", ...}, after `comment` lines. \throw InputError when the
// file cannot be written. \pre every property has one value per triangle.
void write_ply(const std::string& path, const std::vector<Point_3>& points, const std::vector<Triangle>& triangles,
               const std::vector<std::pair<std::string, std::vector<int>>>& face_ints = {},
               const std::vector<std::string>& comment = {});

}  // namespace ism
