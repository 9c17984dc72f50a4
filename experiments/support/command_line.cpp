#include "experiments/support/command_line.h"

#include <filesystem>
#include <iostream>
#include <new>
#include <nlohmann/json.hpp>

#include "kernel/error.h"

namespace ism::experiments {

std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv, const std::string& name,
                                      const std::function<void()>& check) {
  try {
    app.parse(argc, argv);
    if (check) check();
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --help-all, --version
    std::cerr << "error: " << e.what() << " (see " << name << " --help)\n";
    return 2;
  }
  return std::nullopt;
}

int run_reporting_errors(const std::function<int()>& run) {
  try {
    return run();
  } catch (const ism::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "error: " << e.path1().string() << ": " << e.code().message() << "\n";
    return 2;
  } catch (const nlohmann::json::exception& e) {
    std::cerr << "error: cannot write the JSON report: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory\n";
    return 3;
  } catch (const std::exception& e) {
    // A broken internal invariant (logic_error, out_of_range from .at(), ...): one
    // line and its own status instead of an abort.
    std::cerr << "error: internal: " << e.what() << "\n";
    return 4;
  }
}

}  // namespace ism::experiments
