// Reading the feature correspondence of `ism partition` and checking that two meshes
// can be partitioned consistently. Formats (../shared/data/meshes/MANIFEST.md; all ids
// 0-based vertex indices in file order):
//  - pair file: one `iA iB` per line, `#` starts a comment;
//  - landmark list: `.vts` = `id x y z` per line (the id is used), `.pinned` = ids
//    separated by whitespace, optionally prefixed `lk`, anything else = one id per line;
//    two lists correspond row by row.
// Every problem is an InputError(file, problem, where) naming the file at fault.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "kernel/mesh.h"

namespace ism {

using FeaturePairs = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

std::vector<std::uint32_t> read_landmarks(const std::string& path);
FeaturePairs read_feature_pairs(const std::string& path);
// Pairs row by row; InputError(file_b) when the lists differ in length.
FeaturePairs pair_landmarks(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b,
                            const std::string& file_b);

// Kanai's partition control mesh: one face per line, its corners as feature ids
// (counterclockwise seen from outside, at least 3, no repeated corner), `#` comments.
// InputError when a face is too short, repeats a corner or names an id >= features.
std::vector<std::vector<std::uint32_t>> read_control_mesh(const std::string& path, std::size_t features);

// Out-of-range or repeated ids (InputError naming the file the id came from: `file_a`
// for ids on A, `file_b` for ids on B; the same pair file twice).
void check_features(const FeaturePairs& pairs, const Mesh& a, const Mesh& b, const std::string& file_a,
                    const std::string& file_b);

// One connected component each, same genus, same number of boundary loops
// (InputError naming file_b, or file_a for a mesh that is unusable on its own).
void check_partitionable(const Mesh& a, const std::string& file_a, const Mesh& b, const std::string& file_b);

// Where a correspondence comes from: a pair file, or two landmark lists (exactly one
// of the two forms).
struct FeatureFiles {
  std::string pairs, landmarks_a, landmarks_b;
};

// The correspondence the files name, checked against both meshes (check_partitionable,
// then check_features); InputError naming the file at fault.
FeaturePairs read_feature_correspondence(const FeatureFiles& files, const Mesh& a, const std::string& file_a,
                                         const Mesh& b, const std::string& file_b);

// Whether any feature file is named; InputError naming `name` unless exactly one form is.
bool any_feature_file(const FeatureFiles& files);
void require_one_feature_form(const FeatureFiles& files, const std::string& name);

// The pairs the files name, unchecked (the pair file, else the landmark lists row by
// row). \pre require_one_feature_form(files, ...) passed.
FeaturePairs read_feature_files(const FeatureFiles& files);

}  // namespace ism
