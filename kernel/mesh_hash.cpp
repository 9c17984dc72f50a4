#include "kernel/mesh_hash.h"

#include <cstring>

namespace ism {
namespace {

class Fnv1a {
 public:
  void add_u64(std::uint64_t value) {
    for (int byte = 0; byte < 8; ++byte) add_byte(static_cast<std::uint8_t>(value >> (8 * byte)));
  }
  void add_u32(std::uint32_t value) {
    for (int byte = 0; byte < 4; ++byte) add_byte(static_cast<std::uint8_t>(value >> (8 * byte)));
  }
  void add_double(double value) {
    std::uint64_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    add_u64(bits);
  }
  std::uint64_t value() const { return state_; }
  void add_byte(std::uint8_t byte) {
    state_ ^= byte;
    state_ *= 0x100000001b3ULL;
  }
 private:
  std::uint64_t state_ = 0xcbf29ce484222325ULL;
};

}  // namespace

std::uint64_t mesh_hash(const std::vector<Point_3>& points, const std::vector<Triangle>& triangles) {
  Fnv1a hash;
  hash.add_u64(points.size());
  for (const Point_3& p : points) {
    hash.add_double(p.x());
    hash.add_double(p.y());
    hash.add_double(p.z());
  }
  hash.add_u64(triangles.size());
  for (const Triangle& t : triangles)
    for (Index corner : t) hash.add_u32(corner);
  return hash.value();
}

std::uint64_t bytes_hash(std::string_view bytes) {
  Fnv1a hash;
  for (char c : bytes) hash.add_byte(static_cast<std::uint8_t>(c));
  return hash.value();
}

std::string hash_hex(std::uint64_t hash) {
  static const char digits[] = "0123456789abcdef";
  std::string text(16, '0');
  for (int i = 15; i >= 0; --i, hash >>= 4) text[i] = digits[hash & 15];
  return text;
}

}  // namespace ism
