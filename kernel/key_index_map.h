// KeyIndexMap: a hash map from 64-bit keys (two 32-bit ids side by side) to 32-bit
// indices, with open addressing and linear probing in two flat arrays. For lookups on
// the hot path of the overlay, where std::unordered_map allocated one node per entry
// and malloc and free took a tenth of the time. Insertion and lookup only, never
// iteration, so no result can depend on its order.
//
// Invariant: the all-ones key marks an empty slot; it is never a key (ids stay below
// 2^32 - 1, the "none" id).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace ism {

class KeyIndexMap {
 public:
  // Room for n entries without growing.
  void reserve(std::size_t n) {
    if (2 * n > keys_.size()) rehash(2 * n);
  }

  // The index stored for key, after storing `index` there when the key was absent;
  // second is true when it was absent.
  std::pair<std::uint32_t, bool> try_emplace(std::uint64_t key, std::uint32_t index) {
    if (2 * (size_ + 1) > keys_.size()) rehash(2 * (size_ + 1));
    std::size_t slot = home(key);
    while (keys_[slot] != empty) {
      if (keys_[slot] == key) return {indices_[slot], false};
      slot = (slot + 1) & mask_;
    }
    keys_[slot] = key;
    indices_[slot] = index;
    ++size_;
    return {index, true};
  }

  // The index stored for key, or nullptr.
  const std::uint32_t* find(std::uint64_t key) const {
    if (keys_.empty()) return nullptr;
    for (std::size_t slot = home(key);; slot = (slot + 1) & mask_) {
      if (keys_[slot] == key) return &indices_[slot];
      if (keys_[slot] == empty) return nullptr;
    }
  }

  std::size_t size() const { return size_; }

 private:
  static constexpr std::uint64_t empty = ~std::uint64_t(0);

  // Fibonacci hashing: the top bits of key * 2^64 / phi.
  std::size_t home(std::uint64_t key) const { return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_); }

  void rehash(std::size_t at_least) {
    std::size_t capacity = 16;
    int bits = 4;
    while (capacity < at_least) capacity *= 2, ++bits;
    std::vector<std::uint64_t> keys(capacity, empty);
    std::vector<std::uint32_t> indices(capacity);
    keys.swap(keys_);
    indices.swap(indices_);
    mask_ = capacity - 1;
    shift_ = 64 - bits;
    for (std::size_t i = 0; i < keys.size(); ++i) {
      if (keys[i] == empty) continue;
      std::size_t slot = home(keys[i]);
      while (keys_[slot] != empty) slot = (slot + 1) & mask_;
      keys_[slot] = keys[i];
      indices_[slot] = indices[i];
    }
  }

  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> indices_;
  std::size_t size_ = 0, mask_ = 0;
  int shift_ = 64;
};

}  // namespace ism
