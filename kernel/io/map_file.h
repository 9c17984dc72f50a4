// Reading and writing map files (docs/map-format.md). Writing is deterministic and
// every double round-trips; reading checks the syntax, every index range and the
// canonical-place rules (so a loaded map has valid indices and positive weights);
// whether its edges exist, its vertices are nodes once and it is bijective is the
// certificate's question (validation/map_certificate.h), which morph and transfer ask.
#pragma once

#include <string>

#include "kernel/inter_surface_map.h"

namespace ism {

// \throw InputError(path, problem, "line N") on any malformed content.
InterSurfaceMap read_map(const std::string& path);

// Parses the text of a map file; `name` is used in error messages.
InterSurfaceMap parse_map(const std::string& text, const std::string& name);

// \throw InputError when the file cannot be written.
void write_map(const std::string& path, const InterSurfaceMap& map);

// The text write_map writes.
std::string format_map(const InterSurfaceMap& map);

}  // namespace ism
