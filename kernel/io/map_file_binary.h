// The binary map file (`.ismapb`, docs/map-format.md, "Binary form"): the same content
// as the text form, token for token, in a compact lossless encoding: integers as
// unsigned LEB128 varints, doubles as their 8 IEEE-754 bytes (little-endian), so it
// reads back to the identical map and `format_map` of it gives the text file's bytes.
// Reading checks everything the text reader checks (ranges, canonical weights, the
// mesh hashes) and never reads past the end.
#pragma once

#include <string>

#include "kernel/inter_surface_map.h"

namespace ism {

// The first bytes of every binary map file.
inline constexpr char binary_map_magic[] = "ismapb\x01\n";

// Whether `bytes` starts with binary_map_magic.
bool is_binary_map(const std::string& bytes);

std::string format_map_binary(const InterSurfaceMap& map);

// \throw InputError(name, problem, "byte N") on malformed content.
InterSurfaceMap parse_map_binary(const std::string& bytes, const std::string& name);

}  // namespace ism
