// Per-vertex rows of numbers from a text file (one row per vertex, '#' comments), as
// `ism transfer --values` and `ism morph --schedule` read them.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace ism::cli {

// The rows of `path` flattened; every row has `stride` numbers (when 0, the first row's
// count, written back). \throw InputError naming the file and line for a row of the
// wrong length or a non-finite number, and when the file has not `rows` rows (`what`
// names the vertices, e.g. "the source mesh").
std::vector<double> read_value_rows(const std::string& path, std::size_t rows, std::size_t& stride,
                                    const std::string& what);

}  // namespace ism::cli
