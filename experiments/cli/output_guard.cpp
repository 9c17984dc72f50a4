#include "experiments/cli/output_guard.h"

#include <filesystem>

#include "kernel/error.h"

namespace ism::cli {

void refuse_overwriting(const std::string& out, const std::vector<std::string>& inputs) {
  if (out.empty()) return;
  for (const std::string& input : inputs) {
    if (input.empty()) continue;
    std::error_code error;  // a missing file is no input to protect
    if (out == input || std::filesystem::equivalent(out, input, error))
      throw InputError(out, "the output would overwrite the input " + input);
  }
}

}  // namespace ism::cli
