#include "algorithms/parameterization/weights.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace ism {
namespace {

constexpr double pi = 3.14159265358979323846;

Vector_3 edge_vector(const Mesh& m, Vertex_index from, Vertex_index to) { return m.point(to) - m.point(from); }
double length(const Vector_3& v) { return std::sqrt(v.squared_length()); }
double cross_length(const Vector_3& a, const Vector_3& b) { return length(CGAL::cross_product(a, b)); }

// The vertex opposite halfedge h in its face (h must not be a border halfedge).
Vertex_index opposite_vertex(const Mesh& m, Halfedge_index h) { return m.target(m.next(h)); }

// cot of the angle at `apex` in the triangle (apex, i, j).
double cot_at(const Mesh& m, Vertex_index apex, Vertex_index i, Vertex_index j) {
  const Vector_3 a = edge_vector(m, apex, i), b = edge_vector(m, apex, j);
  return (a * b) / cross_length(a, b);
}

// tan of half the angle at i in the triangle (i, j, k).
double tan_half_at(const Mesh& m, Vertex_index i, Vertex_index j, Vertex_index k) {
  const Vector_3 a = edge_vector(m, i, j), b = edge_vector(m, i, k);
  return cross_length(a, b) / (length(a) * length(b) + a * b);
}

// Kanai's kappa term for one triangle {i, j, k}: (l_ik^2 + l_jk^2 - l_ij^2) / A_ijk.
// The transcript's formula is garbled; this is Eck et al.'s (1995) spring constant,
// which equals 4 cot(angle at k): the Eck map and the harmonic map coincide, and the
// tests check that they do.
double kappa_term(const Mesh& m, Vertex_index i, Vertex_index j, Vertex_index k) {
  const double lik2 = CGAL::squared_distance(m.point(i), m.point(k));
  const double ljk2 = CGAL::squared_distance(m.point(j), m.point(k));
  const double lij2 = CGAL::squared_distance(m.point(i), m.point(j));
  const double area = 0.5 * cross_length(edge_vector(m, k, i), edge_vector(m, k, j));
  return (lik2 + ljk2 - lij2) / area;
}

// Sum of a per-triangle term over the (one or two) faces beside edge h.
template <class Term>
double over_edge_faces(const Mesh& m, Halfedge_index h, Term term) {
  double sum = 0;
  for (Halfedge_index g : {h, m.opposite(h)}) {
    if (!m.is_border(g)) sum += term(opposite_vertex(m, g));
  }
  return sum;
}

// Floater (1997): lay the 1-ring out in the plane with true lengths and angles scaled
// to 2 pi, express the centre in each triangle (p_k, p_l, p_l+1) that the ray from
// p_k through the centre crosses, and average. False when some k finds no triangle.
bool floater_weights(const Mesh& m, Vertex_index v, std::vector<double>& weight) {
  const std::vector<Halfedge_index> out = outgoing_halfedges_ccw(m, v);
  const std::size_t d = out.size();
  std::vector<double> angle(d);
  double total = 0;
  for (std::size_t k = 0; k < d; ++k) {
    const Vector_3 a = edge_vector(m, v, m.target(out[k]));
    const Vector_3 b = edge_vector(m, v, m.target(out[(k + 1) % d]));
    angle[k] = std::atan2(cross_length(a, b), a * b);
    total += angle[k];
  }
  std::vector<double> px(d), py(d);
  double phi = 0;
  for (std::size_t k = 0; k < d; ++k) {
    const double r = length(edge_vector(m, v, m.target(out[k])));
    px[k] = r * std::cos(phi);
    py[k] = r * std::sin(phi);
    phi += 2 * pi * angle[k] / total;
  }
  std::vector<double> lambda(d, 0.0);
  for (std::size_t k = 0; k < d; ++k) {
    // Barycentric coordinates of the origin in (p_k, p_l, p_l+1); keep the l whose
    // smallest coordinate is largest (the containing triangle, robustly).
    double best_min = -1;
    std::array<double, 3> best{};
    std::size_t best_l = 0;
    for (std::size_t l = 0; l < d; ++l) {
      const std::size_t l1 = (l + 1) % d;
      if (l == k || l1 == k) continue;
      const double det = (px[l] - px[k]) * (py[l1] - py[k]) - (py[l] - py[k]) * (px[l1] - px[k]);
      if (det == 0) continue;
      const double bl = ((-px[k]) * (py[l1] - py[k]) - (-py[k]) * (px[l1] - px[k])) / det;
      const double bl1 = ((px[l] - px[k]) * (-py[k]) - (py[l] - py[k]) * (-px[k])) / det;
      const double bk = 1 - bl - bl1;
      const double smallest = std::min({bk, bl, bl1});
      if (smallest > best_min) {
        best_min = smallest;
        best = {bk, bl, bl1};
        best_l = l;
      }
    }
    if (best_min < 0) return false;
    lambda[k] += best[0];
    lambda[best_l] += best[1];
    lambda[(best_l + 1) % d] += best[2];
  }
  for (std::size_t k = 0; k < d; ++k) weight[out[k].idx()] = lambda[k] / static_cast<double>(d);
  return true;
}

}  // namespace

const char* to_string(WeightScheme scheme) {
  switch (scheme) {
    case WeightScheme::uniform: return "uniform";
    case WeightScheme::floater: return "floater";
    case WeightScheme::cotangent: return "cotangent";
    case WeightScheme::eck: return "eck";
    case WeightScheme::mean_value: return "mean_value";
  }
  return "?";
}

bool is_symmetric(WeightScheme scheme) {
  return scheme == WeightScheme::uniform || scheme == WeightScheme::cotangent || scheme == WeightScheme::eck;
}

EdgeWeights edge_weights(const Mesh& m, WeightScheme scheme) {
  EdgeWeights result;
  result.weight.assign(m.number_of_halfedges(), 1.0);
  if (scheme == WeightScheme::uniform) return result;
  if (scheme == WeightScheme::floater) {
    for (Vertex_index v : m.vertices()) {
      if (m.is_border(v)) continue;
      if (!floater_weights(m, v, result.weight)) ++result.vertices_with_uniform_fallback;
    }
    return result;
  }
  for (Halfedge_index h : m.halfedges()) {
    const Vertex_index i = m.source(h), j = m.target(h);
    double w = 1;
    switch (scheme) {
      case WeightScheme::cotangent:
        w = over_edge_faces(m, h, [&](Vertex_index k) { return cot_at(m, k, i, j); });
        break;
      case WeightScheme::eck:
        w = over_edge_faces(m, h, [&](Vertex_index k) { return kappa_term(m, i, j, k); });
        break;
      case WeightScheme::mean_value:
        w = over_edge_faces(m, h, [&](Vertex_index k) { return tan_half_at(m, i, j, k); }) /
            length(edge_vector(m, i, j));
        break;
      default: break;
    }
    result.weight[h.idx()] = w;
  }
  return result;
}

std::vector<double> symmetrized_edge_weights(const Mesh& mesh, WeightScheme scheme) {
  std::vector<double> w = edge_weights(mesh, scheme).weight;
  if (is_symmetric(scheme)) return w;
  for (const Edge_index e : mesh.edges()) {
    const Halfedge_index h = mesh.halfedge(e, 0), g = mesh.halfedge(e, 1);
    const double mean = 0.5 * (w[h.idx()] + w[g.idx()]);
    w[h.idx()] = w[g.idx()] = mean;
  }
  return w;
}

}  // namespace ism
