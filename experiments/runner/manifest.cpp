#include "experiments/runner/manifest.h"

#include <charconv>
#include <filesystem>
#include <optional>
#include <set>
#include <sstream>

#include "kernel/error.h"
#include "kernel/io/read_file.h"
#include "kernel/io/text_scanner.h"

namespace ism::experiments {
namespace fs = std::filesystem;

std::string resolve_listed_file(const std::string& file, const std::string& list_path, const std::string& shared_dir) {
  const std::string prefix = "shared:";
  const fs::path p = file.rfind(prefix, 0) == 0 ? fs::path(shared_dir) / file.substr(prefix.size())
                                                : fs::path(list_path).parent_path() / file;
  return fs::is_regular_file(p) ? p.lexically_normal().string() : std::string();
}

namespace {

// `word` as a whole decimal count (a leading '+' allowed) in [low, high]; nothing otherwise.
std::optional<long long> count_in(const std::string& word, long long low, long long high) {
  const char* first = word.data() + (word.size() > 1 && word[0] == '+' ? 1 : 0);
  const char* last = word.data() + word.size();
  long long value = 0;
  const auto [end, error] = std::from_chars(first, last, value);
  if (error != std::errc() || end != last || value < low || value > high) return std::nullopt;
  return value;
}

}  // namespace

std::vector<PairSpec> read_manifest(const std::string& path, const std::string& shared_dir) {
  std::istringstream in(io::read_file(path, "manifest"));
  std::vector<PairSpec> pairs;
  std::set<std::string> names;
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    const std::string where = at_line(line);
    std::vector<std::string> f = io::line_words(text);
    if (f.empty()) continue;
    auto bad = [&](const std::string& problem) { return InputError(path, problem, where); };
    auto resolve = [&](const std::string& file) {
      std::string resolved = resolve_listed_file(file, path, shared_dir);
      if (resolved.empty()) throw bad("no such file: " + file);
      return resolved;
    };
    // A trailing `truth FILE` first, so the correspondence forms below stay as they were.
    std::string truth;
    if (f.size() >= 6 && f[f.size() - 2] == "truth") {
      truth = f.back();
      f.resize(f.size() - 2);
    }
    // A trailing `relax N` (ism only) before it.
    int relax = 0;
    if (f.size() >= 6 && f[f.size() - 2] == "relax") {
      const std::optional<long long> passes = count_in(f.back(), 1, 100);
      if (!passes) throw bad("relax wants a count of passes from 1 to 100");
      relax = static_cast<int>(*passes);
      f.resize(f.size() - 2);
    }
    // A trailing `metric M` (ism only) before that.
    std::string metric;
    if (f.size() >= 6 && f[f.size() - 2] == "metric") {
      metric = f.back();
      if (metric != "stretch" && metric != "conformal") throw bad("metric wants 'stretch' or 'conformal'");
      f.resize(f.size() - 2);
    }
    // A trailing `cross` (ism only) before that.
    const bool cross = f.size() >= 5 && f.back() == "cross";
    if (cross) f.pop_back();
    if (f.size() < 4)
      throw bad("want 'name method mesh_a mesh_b [features FILE | landmarks LA LB [heldout K]] [cross] [metric M] [relax N] [truth FILE]'");
    PairSpec pair;
    pair.name = f[0];
    pair.method = f[1];
    pair.line = line;
    if (pair.method != "ism" && pair.method != "kanai" && pair.method != "sphere")
      throw bad("method '" + pair.method + "' is not ism, kanai or sphere");
    if (!names.insert(pair.name).second) throw bad("the name '" + pair.name + "' is used twice");
    pair.mesh_a = resolve(f[2]);
    pair.mesh_b = resolve(f[3]);
    if (!truth.empty()) pair.truth = resolve(truth);
    if (relax > 0 && pair.method != "ism") throw bad("relax is an option of method ism");
    pair.relaxation_passes = relax;
    if (cross && pair.method != "ism") throw bad("cross is an option of method ism");
    pair.cross_paths = cross;
    if (!metric.empty() && pair.method != "ism") throw bad("metric is an option of method ism");
    pair.conformal = metric == "conformal";
    if (f.size() == 6 && f[4] == "features") {
      pair.features = resolve(f[5]);
    } else if ((f.size() == 7 || f.size() == 9) && f[4] == "landmarks") {
      pair.landmarks_a = resolve(f[5]);
      pair.landmarks_b = resolve(f[6]);
      if (f.size() == 9) {
        if (f[7] != "heldout") throw bad("after the landmarks want 'heldout K'");
        const std::optional<long long> k = count_in(f[8], 3, 1000);
        if (!k) throw bad("heldout wants a count of given landmarks from 3 to 1000");
        pair.given_landmarks = static_cast<std::size_t>(*k);
      }
    } else if (f.size() != 4) {
      throw bad("after the meshes want 'features FILE' or 'landmarks LA LB [heldout K]'");
    }
    const bool has_features = f.size() > 4;
    if (pair.method != "sphere" && !has_features)
      throw bad(pair.method + " needs 'features FILE' or 'landmarks LA LB'");
    if (pair.method == "sphere" && has_features) throw bad("sphere takes no features");
    if (pair.given_landmarks > 0 && !pair.truth.empty()) throw bad("want either 'heldout K' or 'truth FILE', not both");
    pairs.push_back(std::move(pair));
  }
  if (pairs.empty()) throw InputError(path, "no pairs");
  return pairs;
}

}  // namespace ism::experiments
