// Writing a morph as one glTF 2.0 binary file (.glb) that plays in Blender, three.js
// or any glTF viewer: one mesh whose base shape is the first frame and whose morph
// targets are the later frames, and one animation that blends between consecutive
// frames.
//
// Layout (docs/map.md, "glTF"): POSITION of the primitive is frame 0; target k - 1 is
// frame k as a displacement from frame 0 (named "frame_k" in the mesh's
// extras.targetNames); the animation "morph" has one LINEAR sampler on the node's
// weights with key k at time times[k], where target k - 1 has weight 1 and every other
// 0, so between keys the viewer shows (1 - s) frame_k + s frame_{k+1}. glTF stores
// 32-bit floats: the file is for watching; the exact frames are the OBJ files.
#pragma once

#include <string>
#include <vector>

#include "kernel/kernels.h"
#include "kernel/triangle_soup.h"

namespace ism {

// \pre frames.size() >= 2, every frame has the same number of points, times strictly
// increasing with one per frame. \throw InputError when the file cannot be written.
void write_gltf_morph(const std::string& path, const std::vector<std::vector<Point_3>>& frames,
                      const std::vector<Triangle>& triangles, const std::vector<double>& times,
                      const std::string& generator);

}  // namespace ism
