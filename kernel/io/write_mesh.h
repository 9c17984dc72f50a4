// Writing meshes as OBJ with round-trip exact coordinates: every double is written in
// its shortest form that reads back to the same double, so a written file read again
// gives bit-identical points, and the same mesh always gives the same bytes.
#pragma once

#include <string>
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


}  // namespace ism
