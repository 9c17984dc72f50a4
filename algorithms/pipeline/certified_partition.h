// The consistent partition with the validation layer wired in (Schreiner et al. 2004,
// slides 11-12): the full certificate at the end (it sets partition.verdict), and
// the refinement/path/rotation checks after every accepted path on request. Shared by
// `ism partition` and the map pipeline so the certificate is wired in one place.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "algorithms/partition/feature_input.h"
#include "kernel/mesh.h"
#include "kernel/mesh_partition.h"

namespace ism {

// When a certificate runs: once at the end (always), or also after every step.
enum class StepValidation { end, every_step };

struct CertifiedPartitionOptions {
  StepValidation validate = StepValidation::end;
  // Kanai's partition control mesh (faces over feature ids); empty for ISM's own.
  std::vector<std::vector<std::uint32_t>> control_faces;
  bool simplicial_network = false;  // at most one path per feature pair (ISM's base mesh)
  bool order_by_longer_length = false;  // PartitionOptions::order_by_longer_length
  std::size_t max_inserted_features = 64;  // PartitionOptions::max_inserted_features
  const std::atomic<std::size_t>* inserted_limit = nullptr;  // PartitionOptions::inserted_limit
  std::function<void(const std::string&)> progress;  // one line per event, may be empty
};

// \throw PreconditionError when the meshes cannot be partitioned (see
//        partition_consistently); a partition that does not certify is returned with
//        legal == false and its failure.
MeshPartition certified_partition(const Mesh& a, const Mesh& b, const FeaturePairs& features,
                                  const CertifiedPartitionOptions& options = {});

}  // namespace ism
