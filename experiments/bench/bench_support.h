// Shared pieces of the benchmarks: the --shared flag and a reporter that remembers
// each benchmark's time so that ratios of one run can be printed at the end.
#pragma once

#include <benchmark/benchmark.h>

#include <cstring>
#include <map>
#include <optional>
#include <string>

namespace ism::bench {

// Removes `--shared DIR` from the arguments and returns DIR (or the default).
inline std::string take_shared_dir(int& argc, char** argv, std::string fallback) {
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--shared") == 0) {
      fallback = argv[i + 1];
      for (int j = i; j + 2 <= argc; ++j) argv[j] = argv[j + 2];
      argc -= 2;
      break;
    }
  }
  return fallback;
}

class TimeKeepingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      // By the registered name: suffixes such as "/iterations:1/real_time" are left off.
      // With --benchmark_repetitions the median (reported after the repetitions) is the
      // time kept; the other aggregates (mean, stddev) are not times of a run.
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name != "median") continue;
      if (!run.error_occurred && run.iterations > 0) seconds_[run.run_name.function_name] = run.GetAdjustedRealTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }
  // The time per iteration of a finished benchmark, by name.
  std::optional<double> time_of(const std::string& name) const {
    const auto it = seconds_.find(name);
    if (it == seconds_.end()) return std::nullopt;
    return it->second;
  }
  const std::map<std::string, double>& times() const { return seconds_; }

 private:
  std::map<std::string, double> seconds_;
};

}  // namespace ism::bench
