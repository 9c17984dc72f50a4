// No command writes over one of its inputs: the one check every subcommand with an
// output makes before it starts work.
#pragma once

#include <string>
#include <vector>

namespace ism::cli {

// \throw InputError(out, "... would overwrite an input") when `out` names the same
// file as one of `inputs` (empty entries are ignored), by path or by identity.
void refuse_overwriting(const std::string& out, const std::vector<std::string>& inputs);

// \throw InputError(out, ...) when the output file cannot be written where it is
// named: its folder does not exist, or `out` is a folder. Checked before any work, so
// a long computation never ends in "cannot be opened".
void require_writable_file(const std::string& out);

}  // namespace ism::cli
