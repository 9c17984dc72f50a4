#include "algorithms/partition/feature_input.h"

#include <set>
#include <sstream>

#include "kernel/boundary_loops.h"
#include "kernel/error.h"
#include "kernel/io/read_file.h"
#include "kernel/io/text_scanner.h"
#include "kernel/topology.h"

namespace ism {
namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::uint32_t parse_id(const std::string& token, const std::string& file, std::size_t line) {
  std::size_t used = 0;
  unsigned long long v = 0;
  try {
    v = std::stoull(token, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != token.size() || token[0] == '-' || v > 0xffffffffull) {
    throw InputError(file, io::quoted_token(token) + " is not a vertex id", at_line(line));
  }
  return static_cast<std::uint32_t>(v);
}

std::istringstream open(const std::string& path) { return std::istringstream(io::read_file(path)); }

}  // namespace

std::vector<std::uint32_t> read_landmarks(const std::string& path) {
  std::istringstream in = open(path);
  const bool vts = ends_with(path, ".vts"), pinned = ends_with(path, ".pinned");
  std::vector<std::uint32_t> ids;
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::string token;
    if (vts || !pinned) {
      if (!(words >> token)) continue;
      ids.push_back(parse_id(token, path, n));
      if (!vts && (words >> token)) throw InputError(path, "expected one id per line", at_line(n));
      continue;
    }
    while (words >> token) {
      if (token.rfind("lk", 0) == 0) token = token.substr(2);
      if (token.empty()) continue;
      ids.push_back(parse_id(token, path, n));
    }
  }
  if (ids.empty()) throw InputError(path, "lists no landmark");
  return ids;
}

FeaturePairs read_feature_pairs(const std::string& path) {
  std::istringstream in = open(path);
  FeaturePairs pairs;
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::string a, b, extra;
    if (!(words >> a)) continue;
    if (!(words >> b) || (words >> extra)) throw InputError(path, "expected 'iA iB'", at_line(n));
    pairs.push_back({parse_id(a, path, n), parse_id(b, path, n)});
  }
  if (pairs.empty()) throw InputError(path, "lists no feature pair");
  return pairs;
}

std::vector<std::vector<std::uint32_t>> read_control_mesh(const std::string& path, std::size_t features) {
  std::istringstream in = open(path);
  std::vector<std::vector<std::uint32_t>> faces;
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::vector<std::uint32_t> face;
    std::string token;
    while (words >> token) face.push_back(parse_id(token, path, n));
    if (face.empty()) continue;
    const std::string where = at_line(n);
    if (face.size() < 3) throw InputError(path, "a face needs at least 3 corners", where);
    for (std::uint32_t f : face) {
      if (f >= features) throw InputError(path, "feature " + std::to_string(f) + " does not exist (" + std::to_string(features) + " features)", where);
    }
    if (std::set<std::uint32_t>(face.begin(), face.end()).size() != face.size()) throw InputError(path, "a face repeats a corner", where);
    faces.push_back(face);
  }
  if (faces.empty()) throw InputError(path, "lists no face");
  return faces;
}

FeaturePairs pair_landmarks(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b, const std::string& file_b) {
  if (a.size() != b.size()) {
    throw InputError(file_b, "lists " + std::to_string(b.size()) + " landmarks, the other list " + std::to_string(a.size()));
  }
  FeaturePairs pairs;
  for (std::size_t k = 0; k < a.size(); ++k) pairs.push_back({a[k], b[k]});
  return pairs;
}

void check_features(const FeaturePairs& pairs, const Mesh& a, const Mesh& b, const std::string& file_a,
                    const std::string& file_b) {
  std::set<std::uint32_t> seen[2];
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const std::uint32_t id[2] = {pairs[k].first, pairs[k].second};
    const Mesh* m[2] = {&a, &b};
    for (int s = 0; s < 2; ++s) {
      const std::string where = "feature " + std::to_string(k) + " on mesh " + (s == 0 ? "A" : "B");
      const std::string& file = s == 0 ? file_a : file_b;
      if (id[s] >= m[s]->number_of_vertices()) {
        throw InputError(file, "vertex " + std::to_string(id[s]) + " is out of range (" + std::to_string(m[s]->number_of_vertices()) + " vertices)", where);
      }
      if (!seen[s].insert(id[s]).second) throw InputError(file, "vertex " + std::to_string(id[s]) + " is repeated", where);
    }
  }
}

namespace {

std::size_t components(const Mesh& m) {
  std::vector<char> seen(m.number_of_vertices(), 0);
  std::size_t n = 0;
  for (Vertex_index v0 : m.vertices()) {
    if (seen[v0.idx()] || m.is_isolated(v0)) continue;
    ++n;
    std::vector<Vertex_index> stack{v0};
    seen[v0.idx()] = 1;
    while (!stack.empty()) {
      const Vertex_index v = stack.back();
      stack.pop_back();
      for (Vertex_index w : CGAL::vertices_around_target(m.halfedge(v), m)) {
        if (!seen[w.idx()]) {
          seen[w.idx()] = 1;
          stack.push_back(w);
        }
      }
    }
  }
  return n;
}

}  // namespace

void check_partitionable(const Mesh& a, const std::string& file_a, const Mesh& b, const std::string& file_b) {
  for (const auto& [m, file] : {std::pair<const Mesh*, const std::string*>{&a, &file_a}, {&b, &file_b}}) {
    if (components(*m) != 1) throw InputError(*file, "has " + std::to_string(components(*m)) + " connected components, partitioning needs one");
    for (Vertex_index v : m->vertices()) {
      if (m->is_isolated(v)) throw InputError(*file, "has unreferenced vertex " + std::to_string(v.idx()));
    }
  }
  const std::size_t la = boundary_loops(a).size(), lb = boundary_loops(b).size();
  if (la != lb) {
    throw InputError(file_b, "has " + std::to_string(lb) + " boundary loops, " + file_a + " has " + std::to_string(la));
  }
  const long long ga = genus(a), gb = genus(b);
  if (ga != gb) throw InputError(file_b, "has genus " + std::to_string(gb) + ", " + file_a + " has genus " + std::to_string(ga));
}

FeaturePairs read_feature_correspondence(const FeatureFiles& files, const Mesh& a, const std::string& file_a,
                                         const Mesh& b, const std::string& file_b) {
  require_one_feature_form(files, file_a);
  check_partitionable(a, file_a, b, file_b);
  const FeaturePairs pairs = read_feature_files(files);
  if (files.pairs.empty()) check_features(pairs, a, b, files.landmarks_a, files.landmarks_b);
  else check_features(pairs, a, b, files.pairs, files.pairs);
  return pairs;
}

bool any_feature_file(const FeatureFiles& files) {
  return !files.pairs.empty() || !files.landmarks_a.empty() || !files.landmarks_b.empty();
}

void require_one_feature_form(const FeatureFiles& files, const std::string& name) {
  if (files.pairs.empty() == (files.landmarks_a.empty() || files.landmarks_b.empty()))
    throw InputError(name, "give either --features or both --landmarks-a and --landmarks-b");
}

FeaturePairs read_feature_files(const FeatureFiles& files) {
  if (!files.pairs.empty()) return read_feature_pairs(files.pairs);
  return pair_landmarks(read_landmarks(files.landmarks_a), read_landmarks(files.landmarks_b), files.landmarks_b);
}

}  // namespace ism
