#include "experiments/runner/plots.h"

#include <cstdlib>
#include <iostream>

namespace ism::experiments {
namespace {

// One word for /bin/sh, whatever the path holds.
std::string shell_quoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

bool draw_plots(const std::string& dir) {
  // The python3 on PATH may be another installation than Debian's (pyenv, a venv),
  // without Debian's matplotlib: Debian's own is tried next.
  std::string python;
  for (const std::string candidate : {"python3", "/usr/bin/python3"})
    if (std::system((candidate + " -c 'import matplotlib' >/dev/null 2>&1").c_str()) == 0) {
      python = candidate;
      break;
    }
  if (python.empty()) {
    std::cerr << "experiments: plots skipped: python3 with matplotlib is not installed (Debian: python3-matplotlib)\n";
    return false;
  }
  const std::string command = python + " " + shell_quoted(ISM_PLOT_SCRIPT) + " " + shell_quoted(dir);
  if (std::system(command.c_str()) == 0) return true;
  std::cerr << "experiments: plots failed: " << command << "\n";
  return false;
}

}  // namespace ism::experiments
