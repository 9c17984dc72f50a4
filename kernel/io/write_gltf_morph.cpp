#include "kernel/io/write_gltf_morph.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <limits>

#include "kernel/error.h"

namespace ism {
namespace {

// Appends raw bytes to the single buffer, 4-byte aligned as accessors require, and
// returns the new buffer view.
int add_view(tinygltf::Model& model, const void* data, std::size_t bytes, int target) {
  std::vector<unsigned char>& buffer = model.buffers[0].data;
  while (buffer.size() % 4 != 0) buffer.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buffer.size();
  view.byteLength = bytes;
  view.target = target;
  const auto* begin = static_cast<const unsigned char*>(data);
  buffer.insert(buffer.end(), begin, begin + bytes);
  model.bufferViews.push_back(view);
  return static_cast<int>(model.bufferViews.size() - 1);
}

int add_accessor(tinygltf::Model& model, int view, int component, std::size_t count, int type,
                 std::vector<double> min = {}, std::vector<double> max = {}) {
  tinygltf::Accessor a;
  a.bufferView = view;
  a.byteOffset = 0;
  a.componentType = component;
  a.count = count;
  a.type = type;
  a.minValues = std::move(min);
  a.maxValues = std::move(max);
  model.accessors.push_back(a);
  return static_cast<int>(model.accessors.size() - 1);
}

// 3-float vectors with their component-wise bounds (required for POSITION accessors,
// morph targets included).
int add_vec3(tinygltf::Model& model, const std::vector<float>& xyz) {
  std::vector<double> lo(3, std::numeric_limits<double>::infinity()), hi(3, -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < xyz.size(); ++i) {
    lo[i % 3] = std::min(lo[i % 3], static_cast<double>(xyz[i]));
    hi[i % 3] = std::max(hi[i % 3], static_cast<double>(xyz[i]));
  }
  const int view = add_view(model, xyz.data(), xyz.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
  return add_accessor(model, view, TINYGLTF_COMPONENT_TYPE_FLOAT, xyz.size() / 3, TINYGLTF_TYPE_VEC3, lo, hi);
}

}  // namespace

void write_gltf_morph(const std::string& path, const std::vector<std::vector<Point_3>>& frames,
                      const std::vector<Triangle>& triangles, const std::vector<double>& times,
                      const std::string& generator) {
  if (frames.size() < 2 || times.size() != frames.size())
    throw PreconditionError("write_gltf_morph: needs at least two frames and one time per frame");
  const std::size_t n = frames[0].size();
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = generator;
  model.buffers.emplace_back();

  std::vector<float> base(3 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) base[3 * i + c] = static_cast<float>(frames[0][i][c]);
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.attributes["POSITION"] = add_vec3(model, base);
  std::vector<std::uint32_t> indices;
  indices.reserve(3 * triangles.size());
  for (const Triangle& t : triangles) indices.insert(indices.end(), t.begin(), t.end());
  const int index_view = add_view(model, indices.data(), indices.size() * sizeof(std::uint32_t),
                                  TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  primitive.indices =
      add_accessor(model, index_view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, indices.size(), TINYGLTF_TYPE_SCALAR);

  tinygltf::Mesh mesh;
  mesh.name = "morph";
  std::vector<tinygltf::Value> names;
  for (std::size_t k = 1; k < frames.size(); ++k) {
    if (frames[k].size() != n) throw PreconditionError("write_gltf_morph: frames differ in size");
    // Displacements from frame 0, taken in doubles and rounded once to float.
    std::vector<float> displacement(3 * n);
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c) displacement[3 * i + c] = static_cast<float>(frames[k][i][c] - frames[0][i][c]);
    primitive.targets.push_back({{"POSITION", add_vec3(model, displacement)}});
    mesh.weights.push_back(0.0);
    names.emplace_back("frame_" + std::to_string(k));
  }
  mesh.primitives.push_back(primitive);
  tinygltf::Value::Object extras;
  extras["targetNames"] = tinygltf::Value(names);
  mesh.extras = tinygltf::Value(extras);
  model.meshes.push_back(mesh);

  tinygltf::Node node;
  node.mesh = 0;
  node.name = "morph";
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes = {0};
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  // Key k: target k - 1 at weight 1 (key 0: all zero, the base shape).
  const std::size_t targets = frames.size() - 1;
  std::vector<float> key_times(times.begin(), times.end()), weights(frames.size() * targets, 0.0f);
  for (std::size_t k = 1; k < frames.size(); ++k) weights[k * targets + (k - 1)] = 1.0f;
  const int time_view = add_view(model, key_times.data(), key_times.size() * sizeof(float), 0);
  const int time_accessor = add_accessor(model, time_view, TINYGLTF_COMPONENT_TYPE_FLOAT, key_times.size(),
                                         TINYGLTF_TYPE_SCALAR, {key_times.front()}, {key_times.back()});
  const int weight_view = add_view(model, weights.data(), weights.size() * sizeof(float), 0);
  const int weight_accessor =
      add_accessor(model, weight_view, TINYGLTF_COMPONENT_TYPE_FLOAT, weights.size(), TINYGLTF_TYPE_SCALAR);
  tinygltf::Animation animation;
  animation.name = "morph";
  tinygltf::AnimationSampler sampler;
  sampler.input = time_accessor;
  sampler.output = weight_accessor;
  sampler.interpolation = "LINEAR";
  animation.samplers.push_back(sampler);
  tinygltf::AnimationChannel channel;
  channel.sampler = 0;
  channel.target_node = 0;
  channel.target_path = "weights";
  animation.channels.push_back(channel);
  model.animations.push_back(animation);

  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path, "cannot be opened for writing");
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, out, false, true) || !out) throw InputError(path, "write error");
}

}  // namespace ism
