// Reading and writing map files (docs/map-format.md). Writing is deterministic and
// every double round-trips; reading checks the syntax, every index range and the
// canonical-place rules (so a loaded map has valid indices and positive weights);
// whether its edges exist, its vertices are nodes once and it is bijective is the
// certificate's question (validation/map_certificate.h), which morph and transfer ask.
#pragma once

#include <string>

#include "kernel/inter_surface_map.h"

namespace ism {

// Reads the text form or, when the file starts with the binary magic, the binary form
// (kernel/io/map_file_binary.h). \throw InputError(path, problem, "line N" or "byte N")
// on any malformed content.
InterSurfaceMap read_map(const std::string& path);

// Parses the text of a map file; `name` is used in error messages.
InterSurfaceMap parse_map(const std::string& text, const std::string& name);

// Writes the binary form when `path` ends in ".ismapb", the text form otherwise.
// \throw InputError when the file cannot be written.
void write_map(const std::string& path, const InterSurfaceMap& map);

// The options line as both forms store it: "{}" when empty, and '#' (a comment in the
// text form) written as the JSON escape \u0023, which means the same character.
std::string stored_options(const std::string& options_json);

// The text write_map writes.
std::string format_map(const InterSurfaceMap& map);

}  // namespace ism
