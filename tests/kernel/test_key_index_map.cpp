// KeyIndexMap against std::map: the same answers for every insertion and lookup,
// through many growths, with keys chosen to collide in the low and the high bits.
#include <catch2/catch.hpp>

#include <map>

#include "kernel/key_index_map.h"

namespace ism {

TEST_CASE("KeyIndexMap answers as std::map does, through growth and colliding keys", "[kernel]") {
  KeyIndexMap map;
  std::map<std::uint64_t, std::uint32_t> reference;
  std::uint64_t state = 12345;
  for (std::uint32_t i = 0; i < 20000; ++i) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    // Keys from a small set of high and low halves, so that many repeat and collide.
    const std::uint64_t key = (state >> 40) % 97 << 32 | ((state >> 20) % 211) << 12;
    const auto [index, inserted] = map.try_emplace(key, i);
    const auto [it, ref_inserted] = reference.try_emplace(key, i);
    REQUIRE(inserted == ref_inserted);
    REQUIRE(index == it->second);
  }
  CHECK(map.size() == reference.size());
  for (std::uint64_t high = 0; high < 100; ++high)
    for (std::uint64_t low = 0; low < 215; ++low) {
      const std::uint64_t key = high << 32 | low << 12;
      const std::uint32_t* found = map.find(key);
      const auto it = reference.find(key);
      REQUIRE((found != nullptr) == (it != reference.end()));
      if (found != nullptr) CHECK(*found == it->second);
    }
  KeyIndexMap empty;
  CHECK(empty.find(0) == nullptr);
  empty.reserve(1000);
  CHECK(empty.find(42) == nullptr);
  CHECK(empty.try_emplace(42, 7) == std::make_pair(std::uint32_t(7), true));
  CHECK(empty.try_emplace(42, 9) == std::make_pair(std::uint32_t(7), false));
}

}  // namespace ism
