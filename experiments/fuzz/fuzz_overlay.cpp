// libFuzzer target for the exact planar overlay (algorithms/overlay/overlay.h), built
// by scripts/fuzz.sh with -fsanitize=fuzzer,address,undefined.
//
// The bytes describe two triangulated grids of the unit square and moves of their
// vertices: onto lattice points (exact coincidences and collinearities with the other
// grid), onto other vertices, along or off the square's sides. Most moves fold a face
// or break the common boundary. The contract under test:
// - any input gives a MutualTessellation or a PreconditionError, nothing else (no
//   out-of-bounds access, no undefined behaviour, no other exception, no hang);
// - when both embeddings are valid (every face strictly counterclockwise, exactly,
//   and the boundary still the square's) the result is the tessellation: every cell
//   strictly convex and counterclockwise, its nodes inside its two faces, and the
//   cells' areas summing to the square's, all in exact rationals.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "algorithms/overlay/overlay.h"
#include "kernel/error.h"
#include "kernel/kernels.h"
#include "kernel/mesh.h"
#include "kernel/mutual_tessellation.h"
#include "tests/mesh_builders.h"

namespace {

using ism::Exact_rational;
using ism::Point_2;

struct Grid {
  ism::Mesh mesh;
  std::vector<Point_2> uv;
  int n = 0;
};

class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool empty() const { return at_ >= size_; }
  std::uint8_t next() { return at_ < size_ ? data_[at_++] : 0; }

 private:
  const std::uint8_t* data_;
  std::size_t size_, at_ = 0;
};

// n x n quads over [0, 1]^2, row j split along the other diagonal where bit j % 8 of
// `diagonals` is set.
Grid grid(int n, std::uint8_t diagonals) {
  Grid g;
  g.n = n;
  g.mesh = ism::test::flat_grid(n, std::uint32_t(diagonals) * 0x01010101u);
  for (ism::Vertex_index v : g.mesh.vertices()) g.uv.emplace_back(g.mesh.point(v).x(), g.mesh.point(v).y());
  return g;
}

// One move of a vertex of g, decoded from three bytes.
void move_vertex(Grid& g, const Grid& other, Bytes& bytes) {
  const std::uint8_t how = bytes.next(), which = bytes.next(), where = bytes.next();
  const std::size_t v = which % g.uv.size();
  const double lattice = double(2 + how % 15);  // 1/2 ... 1/16 steps: exact or rounded
  const double x = double(where & 15) / lattice, y = double(where >> 4) / lattice;
  switch ((how >> 4) % 5) {
    case 0: g.uv[v] = Point_2(x, y); break;                                      // onto a lattice point
    case 1: g.uv[v] = other.uv[where % other.uv.size()]; break;                  // onto the other's vertex
    case 2: g.uv[v] = g.uv[where % g.uv.size()]; break;                          // onto one of its own
    case 3: g.uv[v] = Point_2(g.uv[v].x() == 0 || g.uv[v].x() == 1 ? g.uv[v].x() : x,
                              g.uv[v].y() == 0 || g.uv[v].y() == 1 ? g.uv[v].y() : y);
      break;                                                                     // along its side
    default: g.uv[v] = Point_2(g.uv[v].x() + (x - 0.5) / 64, g.uv[v].y() + (y - 0.5) / 64); break;  // a nudge
  }
}

bool valid(const Grid& g) {
  for (ism::Face_index f : g.mesh.faces()) {
    const auto h = g.mesh.halfedge(f);
    const Point_2& p = g.uv[g.mesh.source(h).idx()];
    const Point_2& q = g.uv[g.mesh.target(h).idx()];
    const Point_2& r = g.uv[g.mesh.target(g.mesh.next(h)).idx()];
    if (CGAL::orientation(p, q, r) != CGAL::LEFT_TURN) return false;
  }
  // The boundary is still the square's: every border vertex on its own side's line.
  // With every face strictly counterclockwise that makes the grid an embedding of the
  // square (its border winds once around it), so the order along each side is kept.
  const int n = g.n;
  const auto on_side = [&](int i, int j) {
    const Point_2& p = g.uv[std::size_t(j * (n + 1) + i)];
    if (i == 0 && p.x() != 0) return false;
    if (i == n && p.x() != 1) return false;
    if (j == 0 && p.y() != 0) return false;
    if (j == n && p.y() != 1) return false;
    return true;
  };
  for (int k = 0; k <= n; ++k)
    if (!on_side(k, 0) || !on_side(k, n) || !on_side(0, k) || !on_side(n, k)) return false;
  return true;
}

using Exact_point = std::pair<Exact_rational, Exact_rational>;

Exact_rational cross(const Exact_point& p, const Exact_point& q, const Exact_point& r) {
  return (q.first - p.first) * (r.second - p.second) - (q.second - p.second) * (r.first - p.first);
}

// The tessellation's invariants, in exact rationals (the overlay's output is exact).
void check_tessellation(const ism::MutualTessellation& m, const Grid& a, const Grid& b) {
  std::vector<Exact_point> at(m.nodes.size());
  for (std::size_t i = 0; i < m.nodes.size(); ++i) at[i] = ism::exact_position(m, m.nodes[i]);
  const auto face_corners = [](const Grid& g, std::uint32_t face) {
    const auto h = g.mesh.halfedge(ism::Face_index(face));
    std::array<Exact_point, 3> c;
    const ism::Vertex_index v[3] = {g.mesh.source(h), g.mesh.target(h), g.mesh.target(g.mesh.next(h))};
    for (int k = 0; k < 3; ++k) c[k] = {Exact_rational(g.uv[v[k].idx()].x()), Exact_rational(g.uv[v[k].idx()].y())};
    return c;
  };
  Exact_rational area = 0;
  for (const ism::TessellationCell& cell : m.cells) {
    const ism::CellNodes nodes = m.nodes_of(cell);
    if (nodes.size() < 3) __builtin_trap();
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const Exact_point &p = at[nodes[k]], &q = at[nodes[(k + 1) % nodes.size()]], &r = at[nodes[(k + 2) % nodes.size()]];
      if (CGAL::sign(cross(p, q, r)) != CGAL::POSITIVE) __builtin_trap();  // strictly convex, counterclockwise
      for (const auto& corners : {face_corners(a, cell.face_a), face_corners(b, cell.face_b)})
        for (int e = 0; e < 3; ++e)
          if (CGAL::sign(cross(corners[e], corners[(e + 1) % 3], p)) == CGAL::NEGATIVE) __builtin_trap();
    }
    for (std::size_t k = 1; k + 1 < nodes.size(); ++k) area += cross(at[nodes[0]], at[nodes[k]], at[nodes[k + 1]]);
  }
  if (area != Exact_rational(2)) __builtin_trap();  // twice the unit square's area
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes bytes(data, size);
  const std::uint8_t shape_a = bytes.next(), shape_b = bytes.next();
  Grid a = grid(1 + shape_a % 7, bytes.next()), b = grid(1 + shape_b % 7, bytes.next());
  for (int moves = 0; !bytes.empty() && moves < 12; ++moves) {
    const bool on_a = (bytes.next() & 1) == 0;
    on_a ? move_vertex(a, b, bytes) : move_vertex(b, a, bytes);
  }
  const bool both_valid = valid(a) && valid(b);
  for (const bool a_first : {true, false}) {
    try {
      const ism::MutualTessellation m =
          a_first ? ism::overlay_planar({a.mesh, a.uv}, {b.mesh, b.uv}) : ism::overlay_planar({b.mesh, b.uv}, {a.mesh, a.uv});
      if (both_valid) a_first ? check_tessellation(m, a, b) : check_tessellation(m, b, a);
    } catch (const ism::PreconditionError&) {
      if (both_valid) __builtin_trap();  // a valid pair must overlay
    }
  }
  return 0;
}
