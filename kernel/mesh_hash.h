// A fingerprint of a mesh, so that a map file names the meshes it belongs to.
//
// FNV-1a (64 bit) over the vertex count, every coordinate's IEEE-754 bits (x, y, z in
// vertex order, little-endian), the triangle count and every corner index (uint32,
// little-endian, in the file's corner order). It detects a wrong or edited mesh; it is
// not a cryptographic hash.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "kernel/triangle_soup.h"

namespace ism {

std::uint64_t mesh_hash(const std::vector<Point_3>& points, const std::vector<Triangle>& triangles);

// FNV-1a (64 bit) of raw bytes: the fingerprint of an input file as read, for the
// provenance records of experiments.
std::uint64_t bytes_hash(std::string_view bytes);

// The hash as 16 lowercase hex digits, as map files and JSON reports write it.
std::string hash_hex(std::uint64_t hash);

}  // namespace ism
