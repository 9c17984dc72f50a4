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

void require_writable_file(const std::string& out) {
  if (out.empty()) return;
  namespace fs = std::filesystem;
  std::error_code error;
  if (fs::is_directory(out, error)) throw InputError(out, "is a folder, not a file to write");
  const fs::path folder = fs::path(out).parent_path();
  if (!folder.empty() && !fs::is_directory(folder, error))
    throw InputError(out, "cannot be written: the folder " + folder.string() + " does not exist");
}

}  // namespace ism::cli
