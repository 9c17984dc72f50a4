// Whole-file reads for every reader of the project (meshes, maps, feature and
// landmark files, manifests, attribute values), so that a missing file, a folder
// given as a file and an unreadable one get the same one-line error everywhere.
#pragma once

#include <string>

namespace ism::io {

// The file's bytes. \throw InputError(path, ...) when it does not exist, is a
// directory ("is a directory, not a <what>"), cannot be opened or cannot be read.
std::string read_file(const std::string& path, const std::string& what = "file");

}  // namespace ism::io
