// The experiments manifest: one mesh pair per line (docs/experiments.md).
//
//   # comment
//   name method mesh_a mesh_b [features FILE | landmarks LA LB [heldout K]] [cross] [metric M] [relax N] [truth FILE]
//
// method is `ism` or `kanai` (need features or landmarks) or `sphere` (takes neither).
// `heldout K` maps from K of the landmarks (farthest-point order on A from the first)
// and measures where the others land (experiments/runner/landmark_error.h). `truth
// FILE` gives every vertex's true partner (experiments/stress/ground_truth.h, the
// stress suite) and measures where the map sends each vertex instead. Paths
// are relative to the manifest's folder; `shared:REST` is REST inside the shared data
// folder.
#pragma once

#include <string>
#include <vector>

namespace ism::experiments {

struct PairSpec {
  std::string name, method;
  std::string mesh_a, mesh_b;                 // resolved paths
  std::string features;                       // kanai: a pairs file, or
  std::string landmarks_a, landmarks_b;       // kanai: two landmark lists
  std::size_t given_landmarks = 0;            // heldout K: map from K, measure the rest (0: all given)
  int relaxation_passes = 0;                  // ism: a trailing `relax N` (MapPipelineOptions::relaxation_passes)
  bool cross_paths = false;                   // ism: a trailing `cross` (MapPipelineOptions::cross_paths)
  bool conformal = false;                     // ism: `metric conformal` (MapPipelineOptions::metric), else stretch
  std::string truth;                          // a ground truth file, or empty
  int line = 0;                               // in the manifest, 1-based
};

// Every pair of the manifest at `path`, with resolved paths that exist. \throw
// InputError naming the manifest and the line (e.g. "line 7") when a line is malformed,
// a name repeats, a file is missing, or there are no pairs.
std::vector<PairSpec> read_manifest(const std::string& path, const std::string& shared_dir);

// A file named in a list at `list_path`: `shared:REST` is REST inside `shared_dir`,
// anything else is relative to the list's folder. Empty when no such file exists.
std::string resolve_listed_file(const std::string& file, const std::string& list_path, const std::string& shared_dir);

}  // namespace ism::experiments
