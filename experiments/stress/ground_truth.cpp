#include "experiments/stress/ground_truth.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "kernel/error.h"
#include "kernel/io/read_file.h"
#include "kernel/io/text_scanner.h"
#include "kernel/io/write_mesh.h"

namespace ism::experiments {

void write_ground_truth(const std::string& path, const GroundTruth& truth, const std::vector<std::string>& header) {
  std::ostringstream out;
  for (const std::string& line : header) out << "# " << line << "\n";
  out << "ism-ground-truth 1 " << truth.a_to_b.size() << " " << truth.b_to_a.size() << "\n";
  for (const auto* points : {&truth.a_to_b, &truth.b_to_a})
    for (const Point_3& p : *points)
      out << exact_decimal(p.x()) << " " << exact_decimal(p.y()) << " " << exact_decimal(p.z()) << "\n";
  std::ofstream file(path, std::ios::binary);
  file << out.str();
  if (!file.flush()) throw InputError(path, "cannot be written");
}

GroundTruth read_ground_truth(const std::string& path, std::size_t vertices_a, std::size_t vertices_b) {
  std::istringstream in(io::read_file(path, "ground truth"));
  GroundTruth truth;
  std::string text;
  int line = 0;
  bool header = false;
  auto bad = [&](const std::string& problem) { return InputError(path, problem, at_line(line)); };
  while (std::getline(in, text)) {
    ++line;
    const std::vector<std::string> f = io::line_words(text);
    if (f.empty()) continue;
    if (!header) {
      if (f.size() != 4 || f[0] != "ism-ground-truth" || f[1] != "1")
        throw bad("is not a ground truth file: want 'ism-ground-truth 1 NA NB' first");
      if (f[2] != std::to_string(vertices_a) || f[3] != std::to_string(vertices_b))
        throw bad("is for meshes of " + f[2] + " and " + f[3] + " vertices, not " + std::to_string(vertices_a) + " and " +
                  std::to_string(vertices_b));
      header = true;
      continue;
    }
    if (f.size() != 3) throw bad("want 'x y z'");
    double xyz[3];
    for (int k = 0; k < 3; ++k) xyz[k] = io::parse_finite_double(f[k], path, at_line(line));
    std::vector<Point_3>& into = truth.a_to_b.size() < vertices_a ? truth.a_to_b : truth.b_to_a;
    if (&into == &truth.b_to_a && truth.b_to_a.size() == vertices_b) throw bad("more points than NA + NB");
    into.emplace_back(xyz[0], xyz[1], xyz[2]);
  }
  if (!header) throw InputError(path, "is empty: want 'ism-ground-truth 1 NA NB'");
  if (truth.a_to_b.size() != vertices_a || truth.b_to_a.size() != vertices_b)
    throw InputError(path, "ends after " + std::to_string(truth.a_to_b.size() + truth.b_to_a.size()) + " of " +
                               std::to_string(vertices_a + vertices_b) + " points");
  return truth;
}

}  // namespace ism::experiments
