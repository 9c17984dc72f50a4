// libFuzzer target for one of ISM's file readers (issue 13: fuzzed parsers). Built once
// per format by scripts/fuzz.sh with -DISM_FUZZ_FORMAT=obj|off|ply|stl|ismap and
// -fsanitize=fuzzer,address,undefined.
//
// The contract under test: any bytes give either a parsed result or an ism::Error (a
// one-line InputError naming the problem). Anything else, an out-of-bounds access, a
// leak, undefined behaviour, another exception, a hang, is a bug that libFuzzer
// reports with the input that caused it; each such input becomes a fixture test.
#include <cstddef>
#include <cstdint>
#include <string>

#include "kernel/error.h"
#include "kernel/io/map_file.h"
#include "kernel/io/map_file_binary.h"
#include "kernel/io/read_mesh.h"
#include "kernel/io/read_obj_texture.h"

namespace {

#define ISM_FUZZ_STRINGIFY2(x) #x
#define ISM_FUZZ_STRINGIFY(x) ISM_FUZZ_STRINGIFY2(x)

void parse(const std::string& bytes) {
  const std::string format = ISM_FUZZ_STRINGIFY(ISM_FUZZ_FORMAT);
  if (format == "ismap") {
    const ism::InterSurfaceMap map =
        ism::is_binary_map(bytes) ? ism::parse_map_binary(bytes, "fuzz.ismapb") : ism::parse_map(bytes, "fuzz.ismap");
    // What reads must write back and read again to the same map.
    if (ism::format_map(ism::parse_map(ism::format_map(map), "again")) != ism::format_map(map)) __builtin_trap();
    if (ism::format_map(ism::parse_map_binary(ism::format_map_binary(map), "again")) != ism::format_map(map))
      __builtin_trap();
    return;
  }
  const ism::MeshFormat f = format == "obj"   ? ism::MeshFormat::obj
                            : format == "off" ? ism::MeshFormat::off
                            : format == "ply" ? ism::MeshFormat::ply
                                              : ism::MeshFormat::stl;
  const ism::TriangleSoup soup = ism::parse_triangle_soup(bytes, f, "fuzz." + format);
  for (const ism::Triangle& t : soup.triangles)
    for (ism::Index v : t)
      if (v >= soup.points.size()) __builtin_trap();  // the readers' invariant
  if (f == ism::MeshFormat::obj) {
    // The texture reader reads the same text again, against the soup it gave.
    const ism::ObjTexture texture = ism::parse_obj_texture(bytes, "fuzz.obj", soup);
    if (texture.corners.size() != soup.triangles.size()) __builtin_trap();
    for (const auto& corners : texture.corners)
      for (ism::Index t : corners)
        if (t >= texture.coordinates.size()) __builtin_trap();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    parse(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const ism::Error&) {
    // A clear refusal: the expected outcome for most inputs.
  }
  return 0;
}
