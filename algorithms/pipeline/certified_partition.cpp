#include "algorithms/pipeline/certified_partition.h"

#include "algorithms/partition/consistent_partition.h"
#include "validation/partition_certificate.h"

namespace ism {

MeshPartition certified_partition(const Mesh& a, const Mesh& b, const FeaturePairs& features,
                                  const CertifiedPartitionOptions& options) {
  PartitionOptions partition_options;
  partition_options.control_faces = options.control_faces;
  partition_options.simplicial_network = options.simplicial_network;
  partition_options.order_by_longer_length = options.order_by_longer_length;
  partition_options.max_inserted_features = options.max_inserted_features;
  partition_options.inserted_limit = options.inserted_limit;
  partition_options.validate = [&a, &b](const MeshPartition& p) { return certify_partition(p, a, b).failure; };
  partition_options.validate_every_step = options.validate == StepValidation::every_step;
  // Mid-way the network's faces are not disks yet: check refinement, paths and rotations.
  partition_options.validate_step = [&a, &b](const MeshPartition& p) {
    return certify_partition(p, a, b, false).failure;
  };
  partition_options.progress = options.progress;
  return partition_consistently(a, b, features, partition_options);
}

}  // namespace ism
