// No command writes over one of its inputs: the one check every subcommand with an
// output makes before it starts work.
#pragma once

#include <string>
#include <vector>

namespace ism::cli {

// \throw InputError(out, "... would overwrite an input") when `out` names the same
// file as one of `inputs` (empty entries are ignored), by path or by identity.
void refuse_overwriting(const std::string& out, const std::vector<std::string>& inputs);

}  // namespace ism::cli
