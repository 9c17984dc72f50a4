// The runner's plots: experiments/plots/plot_results.py (Python, matplotlib from
// Debian) over a results folder, when python3 with matplotlib is installed; skipped
// with a one-line note on stderr when it is not (docs/experiments.md, "Plots").
#pragma once

#include <string>

namespace ism::experiments {

// Draws DIR/plots/*.png from DIR's results.csv and timings.csv. True when drawn; false
// (after the note or the script's own error on stderr) when skipped or failed.
bool draw_plots(const std::string& dir);

}  // namespace ism::experiments
