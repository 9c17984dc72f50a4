// Path insertion into a refined mesh: split points are the exact interpolation of
// their edge's ends rounded once, and no insertion that succeeds leaves a refined face
// that is not a positive piece of its original face, even when rounding pushes a split
// point off its edge (slivers next to an original corner).
#include <catch2/catch.hpp>

#include <random>

#include "algorithms/partition/refined_mesh.h"
#include "validation/partition_certificate.h"

namespace ism {
namespace {

// One triangle e0, e1, e2 (counterclockwise).
Mesh one_triangle() {
  Mesh m;
  const Vertex_index e0 = m.add_vertex({0, 0, 0}), e1 = m.add_vertex({1, 0, 0}), e2 = m.add_vertex({0, 1, 0});
  m.add_face(e0, e1, e2);
  return m;
}

Halfedge_index halfedge_between(const Mesh& m, std::uint32_t u, std::uint32_t v) {
  const auto [h, found] = CGAL::halfedge(Vertex_index(u), Vertex_index(v), m);
  REQUIRE(found);
  return h;
}

// Weights of a place over the corners e0, e1, e2 of one_triangle(), exactly.
std::array<Exact_rational, 3> exact_weights(const SurfacePoint& p, const Mesh& m) {
  std::array<Exact_rational, 3> w{Exact_rational(0), Exact_rational(0), Exact_rational(0)};
  if (const auto* v = std::get_if<SurfacePoint::OnVertex>(&p.where)) {
    w[v->vertex.idx()] = 1;
  } else if (const auto* e = std::get_if<SurfacePoint::OnEdge>(&p.where)) {
    w[m.target(e->halfedge).idx()] = e->t;
    w[m.source(e->halfedge).idx()] = Exact_rational(1) - Exact_rational(e->t);
  } else {
    const auto& in = std::get<SurfacePoint::InFace>(p.where);
    const Exact_rational sum = Exact_rational(in.weights[0]) + in.weights[1] + in.weights[2];
    const std::array<Vertex_index, 3> c = face_corners(in.face, m);
    for (int k = 0; k < 3; ++k) w[c[k].idx()] = Exact_rational(in.weights[k]) / sum;
  }
  return w;
}

// Whether every face of r is a positive piece of its original face (the certificate's
// own exact evaluation).
bool all_pieces_positive(const RefinedMesh& r, const Mesh& original) {
  for (Face_index f : r.mesh.faces()) {
    const std::array<Vertex_index, 3> v = face_corners(f, r.mesh);
    const auto o = refined_face_orientation({r.place[v[0].idx()], r.place[v[1].idx()], r.place[v[2].idx()]},
                                            Face_index(r.face_original[f.idx()]), original);
    if (!o || *o != Orientation::positive) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("split points are the exact interpolation of their ends, rounded once", "[partition][refinement]") {
  const Mesh m = one_triangle();
  const Face_index f = *m.faces().begin();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int face_cases = 0, edge_cases = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const SurfacePoint a = SurfacePoint::on_edge(halfedge_between(m, 0, 1), unit(rng));
    // Homogeneous weights that do not sum to one, so normalizing in doubles would round.
    const SurfacePoint b = SurfacePoint::in_face(f, unit(rng) + 0.1, unit(rng) + 0.1, unit(rng) + 0.1);
    const double t = unit(rng);
    const SurfacePoint p = interpolate_place(a, b, t, f, m);
    REQUIRE(p.is_face());
    const auto wa = exact_weights(a, m), wb = exact_weights(b, m);
    const auto& in = std::get<SurfacePoint::InFace>(p.where);
    const std::array<Vertex_index, 3> c = face_corners(f, m);
    for (int k = 0; k < 3; ++k) {
      const std::size_t v = c[k].idx();
      CHECK(in.weights[k] == round_to_double(wa[v] + Exact_rational(t) * (wb[v] - wa[v])));
    }
    ++face_cases;
    // Two points of one original edge: the place stays on that edge.
    const SurfacePoint e = SurfacePoint::on_edge(halfedge_between(m, 1, 0), unit(rng));
    const SurfacePoint q = interpolate_place(a, e, t, f, m);
    REQUIRE(q.is_edge());
    const auto& on = std::get<SurfacePoint::OnEdge>(q.where);
    const Exact_rational ta(std::get<SurfacePoint::OnEdge>(a.where).t);
    const Exact_rational te = Exact_rational(1) - Exact_rational(std::get<SurfacePoint::OnEdge>(e.where).t);
    CHECK(on.halfedge == std::get<SurfacePoint::OnEdge>(a.where).halfedge);
    CHECK(on.t == round_to_double(ta + Exact_rational(t) * (te - ta)));
    ++edge_cases;
  }
  CHECK(face_cases == 400);
  CHECK(edge_cases == 400);
}

TEST_CASE("a split point that rounds off its edge is refused, never inserted as a fold", "[partition][refinement]") {
  const Mesh original = one_triangle();
  const Face_index f = *original.faces().begin();
  int inserted = 0, refused = 0;
  // q on e1-e2 next to e1 makes e0, e1, q a sliver; points of edge e0-q then round to
  // places on, or beyond, the sliver's long sides (down to the smallest subnormal).
  for (const double s : {4.9e-324, 1e-310, 3e-200, 1e-17, 7e-17, 2e-16}) {
    for (int k = 1; k < 40; ++k) {
      RefinedMesh r = make_refined_mesh(original);
      TracedPath first;
      first.points = {SurfacePoint::on_vertex(Vertex_index(0)), SurfacePoint::on_edge(halfedge_between(r.mesh, 1, 2), s)};
      first.faces = {f};
      const InsertedPath one = insert_path(r, original, first, 1);
      REQUIRE(one.ok);
      REQUIRE(all_pieces_positive(r, original));
      const Vertex_index q = one.vertices.back();
      // A path e1 -> (a point of edge e0-q) -> e2 splits that edge.
      const Halfedge_index h = CGAL::halfedge(Vertex_index(0), q, r.mesh).first;
      TracedPath second;
      second.points = {SurfacePoint::on_vertex(Vertex_index(1)), SurfacePoint::on_edge(h, k / 40.0),
                       SurfacePoint::on_vertex(Vertex_index(2))};
      second.faces = {r.mesh.face(r.mesh.opposite(h)), r.mesh.face(h)};
      const InsertedPath two = insert_path(r, original, second, 2);
      if (two.ok) {
        ++inserted;
        INFO("s = " << s << ", t = " << k / 40.0);
        CHECK(all_pieces_positive(r, original));
      } else {
        ++refused;
        CHECK(two.failure.find("folds a face") != std::string::npos);
      }
    }
  }
  // Both outcomes occur: the check is exercised and does not refuse everything.
  CHECK(inserted > 0);
  CHECK(refused > 0);
}

}  // namespace ism
