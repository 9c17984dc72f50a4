// The binary map file (kernel/io/map_file_binary.h) on a real tile map with a partition
// (nefertiti / blob) and on an overlay map: text -> binary -> text and binary -> text
// -> binary give the same bytes, the certificate's verdict is the same, and truncated or
// corrupted files are refused with a located InputError, never a crash.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>

#include "algorithms/partition/feature_input.h"
#include "algorithms/pipeline/map_pipeline.h"
#include "kernel/error.h"
#include "kernel/io/map_file.h"
#include "kernel/io/map_file_binary.h"
#include "kernel/mesh.h"
#include "tests/brute_force_overlay.h"
#include "tests/test_paths.h"
#include "validation/map_certificate.h"

namespace ism {
namespace {

const InterSurfaceMap& partitioned_map() {
  static const InterSurfaceMap map = [] {
    const Mesh a = read_mesh(test::shared_mesh("cgal/nefertiti.off"));
    const Mesh b = read_mesh(test::shared_mesh("cgal/blob.off"));
    MapPipelineOptions options;
    options.method = MapMethod::kanai;
    return compute_map(a, b, read_feature_pairs(test::fixture("partition/nefertiti_blob.pairs")), options).map;
  }();
  return map;
}

}  // namespace

TEST_CASE("binary map files are lossless both ways and certify alike", "[map_file][binary]") {
  const InterSurfaceMap overlay = test::overlay_map(5, 7);
  for (const InterSurfaceMap* map : {&partitioned_map(), &overlay}) {
    const std::string text = format_map(*map);
    const std::string binary = format_map_binary(parse_map(text, "text"));
    REQUIRE(is_binary_map(binary));
    CHECK_FALSE(is_binary_map(text));
    const InterSurfaceMap back = parse_map_binary(binary, "binary");
    CHECK(format_map(back) == text);
    CHECK(format_map_binary(parse_map(format_map(back), "again")) == binary);
    CHECK(back.has_partition == map->has_partition);
    CHECK(certify_map(back).valid == certify_map(*map).valid);
    CHECK(binary.size() * 2 < text.size());
  }
  CHECK(partitioned_map().has_partition);
}

TEST_CASE("read_map recognizes the binary form, write_map writes it for .ismapb", "[map_file][binary]") {
  const std::string path = "test_map_file_binary.ismapb";
  write_map(path, partitioned_map());
  std::ifstream in(path, std::ios::binary);
  std::string head(6, '\0');
  in.read(head.data(), 6);
  CHECK(head == "ismapb");
  CHECK(format_map(read_map(path)) == format_map(partitioned_map()));
  std::remove(path.c_str());
}

TEST_CASE("truncated and corrupted binary map files are refused with a located error", "[map_file][binary]") {
  const std::string binary = format_map_binary(test::overlay_map(3, 4));
  // Every proper prefix is refused.
  for (std::size_t n = 0; n < binary.size(); ++n) {
    INFO("prefix " << n);
    CHECK_THROWS_AS(parse_map_binary(binary.substr(0, n), "cut"), InputError);
  }
  CHECK_THROWS_AS(parse_map_binary(binary + "x", "long"), InputError);
  // Any single byte changed: refused, or read as some map (a weight's low bits), never a
  // crash or another exception.
  std::size_t refused = 0;
  for (std::size_t at = 0; at < binary.size(); ++at) {
    for (const unsigned char flip : {0x01, 0x80, 0xff}) {
      std::string bad = binary;
      bad[at] = static_cast<char>(static_cast<unsigned char>(bad[at]) ^ flip);
      try {
        parse_map_binary(bad, "flipped");
      } catch (const InputError& e) {
        ++refused;
        CHECK(std::string(e.what()).find("byte ") != std::string::npos);
      }
    }
  }
  CHECK(refused > binary.size());
}

}  // namespace ism
