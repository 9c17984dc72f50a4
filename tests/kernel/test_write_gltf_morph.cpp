// The glTF morph writer (kernel/io/write_gltf_morph.h), read back with tinygltf's own
// loader: the base shape is frame 0, base + target k - 1 is frame k (to float
// precision), the animation's keys select one frame each, and the bytes are the same
// every time.
#include <catch2/catch.hpp>

#include <tiny_gltf.h>

#include <cstdio>
#include <fstream>
#include <iterator>

#include "kernel/error.h"
#include "kernel/io/write_gltf_morph.h"

namespace ism {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

template <class T>
const T* accessor_data(const tinygltf::Model& model, int accessor) {
  const tinygltf::Accessor& a = model.accessors.at(accessor);
  const tinygltf::BufferView& v = model.bufferViews.at(a.bufferView);
  return reinterpret_cast<const T*>(model.buffers.at(v.buffer).data.data() + v.byteOffset + a.byteOffset);
}

}  // namespace

TEST_CASE("a morph as one glTF file: base shape, one target per later frame, an animation through them",
          "[io][gltf]") {
  const std::vector<Triangle> triangles{{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}};
  std::vector<std::vector<Point_3>> frames;
  for (int k = 0; k < 3; ++k) {
    const double s = 1.0 + 0.5 * k;
    frames.push_back({{0, 0, 0}, {s, 0.1 * k, 0}, {0, s, 0.3}, {0.2 * k, 0, s}});
  }
  const std::vector<double> times{0.0, 1.0, 2.0};
  const std::string path = "test_write_gltf_morph.glb", again = "test_write_gltf_morph_again.glb";
  write_gltf_morph(path, frames, triangles, times, "ism test");
  write_gltf_morph(again, frames, triangles, times, "ism test");
  CHECK(slurp(path) == slurp(again));

  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string error, warning;
  REQUIRE(loader.LoadBinaryFromFile(&model, &error, &warning, path));
  INFO(error << warning);
  REQUIRE(model.meshes.size() == 1);
  const tinygltf::Primitive& primitive = model.meshes[0].primitives.at(0);
  CHECK(primitive.mode == TINYGLTF_MODE_TRIANGLES);
  REQUIRE(primitive.targets.size() == 2);
  CHECK(model.meshes[0].weights == std::vector<double>{0, 0});
  const int position = primitive.attributes.at("POSITION");
  REQUIRE(model.accessors[position].count == 4);
  CHECK(model.accessors[position].minValues.size() == 3);
  const float* base = accessor_data<float>(model, position);
  const std::uint32_t* indices = accessor_data<std::uint32_t>(model, primitive.indices);
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int c = 0; c < 3; ++c) CHECK(indices[3 * t + c] == triangles[t][c]);
  for (std::size_t k = 1; k < frames.size(); ++k) {
    const int target = primitive.targets[k - 1].at("POSITION");
    CHECK(model.accessors[target].maxValues.size() == 3);
    const float* d = accessor_data<float>(model, target);
    for (std::size_t i = 0; i < 4; ++i)
      for (int c = 0; c < 3; ++c) CHECK(base[3 * i + c] + d[3 * i + c] == Approx(frames[k][i][c]).margin(1e-6));
  }
  REQUIRE(model.animations.size() == 1);
  const tinygltf::AnimationSampler& sampler = model.animations[0].samplers.at(0);
  CHECK(sampler.interpolation == "LINEAR");
  CHECK(model.animations[0].channels.at(0).target_path == "weights");
  const float* key_times = accessor_data<float>(model, sampler.input);
  const float* weights = accessor_data<float>(model, sampler.output);
  REQUIRE(model.accessors[sampler.output].count == 3 * 2);
  for (int k = 0; k < 3; ++k) {
    CHECK(key_times[k] == static_cast<float>(times[k]));
    for (int j = 0; j < 2; ++j) CHECK(weights[2 * k + j] == (k >= 1 && j == k - 1 ? 1.0f : 0.0f));
  }
  std::remove(path.c_str());
  std::remove(again.c_str());
  CHECK_THROWS_AS(write_gltf_morph(path, {frames[0]}, triangles, {0.0}, "x"), PreconditionError);
  CHECK_THROWS_AS(write_gltf_morph("/nonexistent-folder/x.glb", frames, triangles, times, "x"), InputError);
}

}  // namespace ism
