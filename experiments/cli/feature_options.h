// The feature options shared by `ism partition` and `ism map`:
// --features PAIRS | --landmarks-a LA --landmarks-b LB (algorithms/partition/feature_input.h).
#pragma once

#include <CLI/CLI.hpp>

#include "algorithms/partition/feature_input.h"

namespace ism::cli {

void add_feature_options(CLI::App& cmd, FeatureFiles& files);

}  // namespace ism::cli
