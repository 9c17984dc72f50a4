// The two ends of every program's main(): parsing the command line and running the
// program, with each way either can fail turned into one line on stderr and an exit
// status, never an abort.
//   0 success (and --help, --version), 2 a usage error or bad input (ism::Error, a
//   filesystem error, a JSON report that cannot be written), 3 out of memory,
//   4 a broken internal invariant (any other std::exception).
// The program's own run() may return other statuses (1: not certified).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <string>

namespace ism::experiments {

// Parses argv into app and then calls `check` (further usage checks, which may throw
// CLI::ParseError). Returns the status to exit with when the program should stop here
// (help printed: 0; a usage error, reported as "error: ... (see NAME --help)": 2), or
// nothing when it should run.
std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv, const std::string& name,
                                      const std::function<void()>& check = {});

// run(), with every exception it lets out reported as one "error: ..." line and
// mapped to the statuses above.
int run_reporting_errors(const std::function<int()>& run);

}  // namespace ism::experiments
