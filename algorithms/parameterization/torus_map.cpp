#include "algorithms/parameterization/torus_map.h"

#include <Eigen/SparseCholesky>
#include <cmath>
#include <limits>
#include <queue>

#include "algorithms/parameterization/chart_stretch.h"
#include "kernel/error.h"
#include "kernel/topology.h"

namespace ism {

namespace {

using Form = std::vector<Lattice_shift>;  // an integer 2-vector per halfedge

// Primal spanning tree (breadth first from vertex 0), then a dual spanning tree of the
// faces over the remaining edges (breadth first from face 0). Returns the edges in
// neither: 2g of them, whose loops through the tree generate the first homology.
struct TreeCotree {
  std::vector<char> in_tree;                 // per edge
  std::vector<Face_index> face_order;        // dual breadth-first order, root first
  std::vector<Halfedge_index> parent_side;   // per face: its halfedge toward the parent face
  std::vector<Edge_index> generators;
};

TreeCotree tree_cotree(const Mesh& mesh) {
  TreeCotree t;
  t.in_tree.assign(mesh.number_of_edges(), 0);
  std::vector<char> reached(mesh.number_of_vertices(), 0);
  std::queue<Vertex_index> vertices;
  vertices.push(*mesh.vertices().begin());
  reached[vertices.front().idx()] = 1;
  while (!vertices.empty()) {
    const Vertex_index v = vertices.front();
    vertices.pop();
    for (const Halfedge_index h : outgoing_halfedges_ccw(mesh, v)) {
      const Vertex_index w = mesh.target(h);
      if (reached[w.idx()]) continue;
      reached[w.idx()] = 1;
      t.in_tree[mesh.edge(h).idx()] = 1;
      vertices.push(w);
    }
  }
  for (const Vertex_index v : mesh.vertices())
    if (!reached[v.idx()]) throw PreconditionError("a flat torus map needs a connected mesh (vertex " +
                                                   std::to_string(v.idx()) + " is in another component)");
  std::vector<char> in_cotree(mesh.number_of_edges(), 0);
  t.parent_side.assign(mesh.number_of_faces(), Halfedge_index());
  std::vector<char> seen(mesh.number_of_faces(), 0);
  const Face_index root = *mesh.faces().begin();
  t.face_order.push_back(root);
  seen[root.idx()] = 1;
  for (std::size_t next = 0; next < t.face_order.size(); ++next) {
    const Face_index f = t.face_order[next];
    for (const Halfedge_index h : mesh.halfedges_around_face(mesh.halfedge(f))) {
      const Edge_index e = mesh.edge(h);
      const Face_index g = mesh.face(mesh.opposite(h));
      if (t.in_tree[e.idx()] || seen[g.idx()]) continue;
      seen[g.idx()] = 1;
      in_cotree[e.idx()] = 1;
      t.parent_side[g.idx()] = mesh.opposite(h);
      t.face_order.push_back(g);
    }
  }
  for (const Edge_index e : mesh.edges())
    if (!t.in_tree[e.idx()] && !in_cotree[e.idx()]) t.generators.push_back(e);
  return t;
}

// The closed integer 1-forms dual to the two generators: zero on the tree, e_k on
// generator k (along mesh.halfedge(e)), and on each cotree edge whatever closes its
// child face, leaves first (the root face then closes by itself: the sum over all
// faces of a closed surface telescopes to zero).
Form generator_forms(const Mesh& mesh, const TreeCotree& t) {
  Form form(mesh.number_of_halfedges(), Lattice_shift{0, 0});
  for (int k = 0; k < 2; ++k) {
    const Halfedge_index h = mesh.halfedge(t.generators[k]);
    form[h.idx()][k] = 1;
    form[mesh.opposite(h).idx()][k] = -1;
  }
  for (std::size_t i = t.face_order.size(); i-- > 1;) {
    const Face_index f = t.face_order[i];
    const Halfedge_index up = t.parent_side[f.idx()];
    Lattice_shift sum{0, 0};
    for (const Halfedge_index h : mesh.halfedges_around_face(up)) {
      if (h == up) continue;
      sum[0] += form[h.idx()][0];
      sum[1] += form[h.idx()][1];
    }
    form[up.idx()] = {-sum[0], -sum[1]};
    form[mesh.opposite(up).idx()] = sum;
  }
  return form;
}

// The harmonic map in the class of `form`: sum_h w_h (u_s - u_t - form_h) = 0 at every
// vertex s, vertex 0 pinned at the origin (the map is unique up to a translation).
std::vector<std::array<double, 2>> harmonic_map(const Mesh& mesh, const std::vector<double>& w, const Form& form) {
  const int n = static_cast<int>(mesh.number_of_vertices());
  using SparseMatrix = Eigen::SparseMatrix<double>;
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n - 1, 2);
  for (const Vertex_index s : mesh.vertices()) {
    if (s.idx() == 0) continue;
    const int row = static_cast<int>(s.idx()) - 1;
    double diagonal = 0;
    for (const Halfedge_index h : outgoing_halfedges_ccw(mesh, s)) {
      const double weight = w[h.idx()];
      diagonal += weight;
      const int t = static_cast<int>(mesh.target(h).idx());
      if (t != 0) entries.emplace_back(row, t - 1, -weight);
      rhs(row, 0) += weight * form[h.idx()][0];
      rhs(row, 1) += weight * form[h.idx()][1];
    }
    entries.emplace_back(row, row, diagonal);
  }
  SparseMatrix matrix(n - 1, n - 1);
  matrix.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<SparseMatrix> ldlt(matrix);
  if (ldlt.info() != Eigen::Success)
    throw PreconditionError("the torus map's Laplacian cannot be factorized (weights not positive?)");
  Eigen::MatrixXd u = ldlt.solve(rhs);
  // One step of iterative refinement: the map is certified on these doubles.
  u += ldlt.solve(rhs - matrix * u);
  if (!u.allFinite()) throw PreconditionError("the torus map's linear solve gave non-finite positions");
  std::vector<std::array<double, 2>> out(n, {0.0, 0.0});
  for (int i = 1; i < n; ++i) out[i] = {u(i - 1, 0), u(i - 1, 1)};
  return out;
}

using Basis = std::array<std::array<long long, 2>, 2>;  // rows: the new coordinates

// Lagrange-Gauss reduction of the positive quadratic form q over Z^2: the unimodular
// basis whose vectors are shortest, which for 2 x 2 forms minimizes trace(A Q A^T),
// the Dirichlet energy of the map A u.
Basis reduced_basis(const std::array<double, 3>& q) {  // q = (q00, q01, q11)
  const auto dot = [&q](const std::array<long long, 2>& x, const std::array<long long, 2>& y) {
    return q[0] * x[0] * y[0] + q[1] * (x[0] * y[1] + x[1] * y[0]) + q[2] * x[1] * y[1];
  };
  std::array<long long, 2> b1{1, 0}, b2{0, 1};
  for (int round = 0; round < 200; ++round) {
    if (dot(b2, b2) < dot(b1, b1)) std::swap(b1, b2);
    const long long m = std::llround(dot(b1, b2) / dot(b1, b1));
    if (m == 0) break;
    b2 = {b2[0] - m * b1[0], b2[1] - m * b1[1]};
  }
  return {b1, b2};
}

// Sander et al.'s L2 stretch of the chart -> surface map, scaled so that a map that is an
// isometry up to a uniform scale gives 1; with `per_vertex`, also each vertex's
// stretch over its faces (area-weighted), relative to the whole.
double l2_stretch(const Mesh& mesh, const TorusChart& chart, std::vector<double>* per_vertex) {
  double sum = 0, surface_area = 0, chart_area = 0;
  std::vector<double> vertex_sum(mesh.number_of_vertices(), 0), vertex_area(mesh.number_of_vertices(), 0);
  for (const Face_index f : mesh.faces()) {
    const Halfedge_index h0 = mesh.halfedge(f), h1 = mesh.next(h0), h2 = mesh.next(h1);
    const std::array<Vertex_index, 3> c{mesh.target(h0), mesh.target(h1), mesh.target(h2)};
    const Point_2 p0 = chart.uv[c[0].idx()];
    const Lattice_shift s1 = chart.shift[h1.idx()], s2 = chart.shift[h2.idx()];
    const Point_2 p1(chart.uv[c[1].idx()].x() + s1[0], chart.uv[c[1].idx()].y() + s1[1]);
    const Point_2 p2(chart.uv[c[2].idx()].x() + s1[0] + s2[0], chart.uv[c[2].idx()].y() + s1[1] + s2[1]);
    const double twice_a2 = (p1.x() - p0.x()) * (p2.y() - p0.y()) - (p1.y() - p0.y()) * (p2.x() - p0.x());
    const std::array<Point_3, 3> q{mesh.point(c[0]), mesh.point(c[1]), mesh.point(c[2])};
    const double a3 = 0.5 * std::sqrt(CGAL::cross_product(q[1] - q[0], q[2] - q[0]).squared_length());
    chart_area += 0.5 * twice_a2;
    surface_area += a3;
    const double stretch2 = l2_stretch_squared({p0, p1, p2}, q);
    sum += a3 * stretch2;
    for (const Vertex_index v : c) {
      vertex_sum[v.idx()] += a3 * stretch2;
      vertex_area[v.idx()] += a3;
    }
  }
  const double whole = std::sqrt(sum / surface_area);
  if (per_vertex) {
    per_vertex->resize(mesh.number_of_vertices());
    for (std::size_t v = 0; v < vertex_sum.size(); ++v)
      (*per_vertex)[v] = vertex_area[v] > 0 ? std::sqrt(vertex_sum[v] / vertex_area[v]) / whole : 1.0;
  }
  return normalized_l2_stretch(sum, surface_area, chart_area);
}

// The harmonic map for weights w in the class of `form`, in the reduced, counterclockwise
// basis, as a chart with points in [0, 1)^2.
TorusMap reduced_torus_map(const Mesh& mesh, const std::vector<double>& w, const Form& form) {
  const std::vector<std::array<double, 2>> u = harmonic_map(mesh, w, form);

  // Energy form and orientation of the map in the generators' basis.
  std::array<double, 3> q{0, 0, 0};
  for (const Edge_index e : mesh.edges()) {
    const Halfedge_index h = mesh.halfedge(e);
    const auto s = u[mesh.source(h).idx()], d = u[mesh.target(h).idx()];
    const double dx = d[0] + form[h.idx()][0] - s[0], dy = d[1] + form[h.idx()][1] - s[1];
    q[0] += w[h.idx()] * dx * dx;
    q[1] += w[h.idx()] * dx * dy;
    q[2] += w[h.idx()] * dy * dy;
  }
  double area = 0;
  for (const Face_index f : mesh.faces()) {
    const Halfedge_index h0 = mesh.halfedge(f), h1 = mesh.next(h0);
    const auto a = u[mesh.source(h1).idx()], b = u[mesh.target(h1).idx()], c = u[mesh.target(mesh.next(h1)).idx()];
    const double bx = b[0] + form[h1.idx()][0] - a[0], by = b[1] + form[h1.idx()][1] - a[1];
    const double cx = c[0] - form[h0.idx()][0] - a[0], cy = c[1] - form[h0.idx()][1] - a[1];
    area += bx * cy - by * cx;
  }
  if (!(q[0] > 0 && q[2] > 0 && q[0] * q[2] - q[1] * q[1] > 0))
    throw PreconditionError("the torus map collapsed (its energy form is not positive definite)");
  Basis basis = reduced_basis(q);
  const long long det = basis[0][0] * basis[1][1] - basis[0][1] * basis[1][0];
  if ((det > 0) != (area > 0)) basis[1] = {-basis[1][0], -basis[1][1]};

  TorusMap result;
  TorusChart& chart = result.chart;
  const auto apply = [&basis](double x, double y, int k) { return basis[k][0] * x + basis[k][1] * y; };
  std::vector<std::array<long long, 2>> cell(u.size());
  chart.uv.reserve(u.size());
  for (std::size_t v = 0; v < u.size(); ++v) {
    const double x = apply(u[v][0], u[v][1], 0), y = apply(u[v][0], u[v][1], 1);
    // x - floor(x) is exact except for tiny negative x, where it rounds up to 1: that
    // point goes to 0 of the next cell instead (the chart is certified as it is).
    const auto reduce = [](double t, long long& whole) {
      if (!(std::abs(t) < 1e9)) throw PreconditionError("the torus map's chart coordinates are out of range");
      const double f = std::floor(t);
      whole = static_cast<long long>(f);
      const double r = t - f;
      if (r < 1.0) return r;
      ++whole;
      return 0.0;
    };
    const double rx = reduce(x, cell[v][0]), ry = reduce(y, cell[v][1]);
    chart.uv.emplace_back(rx, ry);
  }
  chart.shift.resize(mesh.number_of_halfedges());
  for (const Halfedge_index h : mesh.halfedges()) {
    const auto& j = form[h.idx()];
    const auto& s = cell[mesh.source(h).idx()];
    const auto& d = cell[mesh.target(h).idx()];
    for (int k = 0; k < 2; ++k)
      chart.shift[h.idx()][k] = static_cast<int>(basis[k][0] * j[0] + basis[k][1] * j[1] + d[k] - s[k]);
  }
  const auto norm = [&q](const std::array<long long, 2>& x) {
    return q[0] * x[0] * x[0] + 2 * q[1] * x[0] * x[1] + q[2] * x[1] * x[1];
  };
  result.dirichlet_energy = norm(basis[0]) + norm(basis[1]);
  result.l2_stretch = l2_stretch(mesh, chart, nullptr);
  return result;
}

}  // namespace

TorusMap map_to_flat_torus(const Mesh& mesh, const TorusMapOptions& options) {
  if (mesh.is_empty()) throw PreconditionError("a flat torus map needs a mesh (this one is empty)");
  for (const Halfedge_index h : mesh.halfedges())
    if (mesh.is_border(h)) throw PreconditionError("a flat torus map needs a closed mesh (this one has a boundary)");
  const long long chi = euler_characteristic(mesh);
  if (chi != 0)
    throw PreconditionError("a flat torus map needs genus 1 (Euler characteristic 0, found " + std::to_string(chi) + ")");
  const TreeCotree t = tree_cotree(mesh);
  if (t.generators.size() != 2) throw PreconditionError("tree-cotree left no two homology generators");
  const Form form = generator_forms(mesh, t);
  // GGT need w_ij = w_ji for the harmonic map to exist in every class (asymmetric
  // weights leave one period unreachable), so asymmetric schemes are averaged.
  std::vector<double> w = symmetrized_edge_weights(mesh, options.weights);
  for (const double x : w)
    if (!std::isfinite(x) || !(x > 0))
      throw PreconditionError(std::string("the torus map needs positive finite weights; ") + to_string(options.weights) +
                              " weights are not (a near-degenerate face?)");
  TorusMap best = reduced_torus_map(mesh, w, form);
  // Yoshizawa, Belyaev and Seidel 2004: divide each edge's weight by the stretch at its
  // ends and solve again; where the map squeezes the surface the weights drop and the
  // map opens up. Weights stay positive and symmetric, so GGT still apply. The least
  // stretched iterate is kept.
  TorusMap current = best;
  for (int round = 0; round < options.stretch_rounds; ++round) {
    std::vector<double> sigma;
    l2_stretch(mesh, current.chart, &sigma);
    for (const Edge_index e : mesh.edges()) {
      const Halfedge_index h = mesh.halfedge(e, 0), g = mesh.halfedge(e, 1);
      const double s = 0.5 * (sigma[mesh.source(h).idx()] + sigma[mesh.target(h).idx()]);
      if (!(s > 0) || !std::isfinite(s)) continue;
      w[h.idx()] /= s;
      w[g.idx()] = w[h.idx()];
    }
    current = reduced_torus_map(mesh, w, form);
    if (!(current.l2_stretch < best.l2_stretch)) break;
    best = current;
  }
  return best;
}

}  // namespace ism
