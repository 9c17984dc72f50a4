// What a result needs to be reproduced besides its inputs (issue 13: records that make
// a result reproducible): the build that computed it and the machine it ran on, and
// the fingerprints of the input files as read.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace ism::experiments {

// {"ism_version": git describe at build time, "compiler", "cgal", "eigen", "gmp",
//  "build": "Release"/..., "cores": hardware threads}.
nlohmann::ordered_json build_provenance();

// FNV-1a 64 (kernel/mesh_hash.h) of the file's bytes as 16 hex digits; "" for an empty
// path. \throw InputError when the file cannot be read.
std::string file_hash(const std::string& path);

}  // namespace ism::experiments
