#include "experiments/cli/feature_options.h"

namespace ism::cli {

void add_feature_options(CLI::App& cmd, FeatureFiles& files) {
  cmd.add_option("--features", files.pairs, "feature pairs: one 'iA iB' per line (0-based vertex ids)");
  cmd.add_option("--landmarks-a", files.landmarks_a, "landmarks on A (.vts, .pinned or one id per line)");
  cmd.add_option("--landmarks-b", files.landmarks_b, "landmarks on B, corresponding row by row");
}

}  // namespace ism::cli
