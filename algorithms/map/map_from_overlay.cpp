#include "algorithms/map/map_from_overlay.h"

#include <algorithm>
#include <optional>
#include <vector>

#include "kernel/error.h"
#include "kernel/run_both.h"

namespace ism {
namespace {

using Q = Exact_rational;

// A non-border face at vertex v (every vertex of a valid mesh has one).
Face_index face_at(const Mesh& mesh, Vertex_index v) {
  for (Halfedge_index h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh))
    if (!mesh.is_border(h)) return mesh.face(h);
  throw PreconditionError("add_overlay: an isolated vertex");
}

// Weights w over vertices `ids` (repeats allowed, zeros ignored) as a place in face f.
ExactSurfacePoint::InFace over_face(const Mesh& mesh, Face_index f, const std::array<std::uint32_t, 3>& ids,
                                    const std::array<Q, 3>& w) {
  ExactSurfacePoint::InFace out{f, {0, 0, 0}};
  const auto corners = face_corners(f, mesh);
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k)
      if (corners[k].idx() == ids[i]) add_exact(out.weights[k], w[i]);
  return out;
}

// The exact place, on the tessellated mesh, of an overlay node: weights over the
// corners of one of its faces.
ExactSurfacePoint::InFace place_on_tessellated(const MutualTessellation& m, const TessellationNode& node, int side,
                                               OverlayDomain domain, const Mesh& mesh) {
  const MeshPlace& place = side == 0 ? node.on_a : node.on_b;
  switch (place.kind) {
    case MeshPlace::Kind::vertex:
      return over_face(mesh, face_at(mesh, Vertex_index(place.corners[0])), {place.corners[0], place.corners[0], place.corners[0]},
                       {1, 0, 0});
    case MeshPlace::Kind::edge: {
      const Q t = domain == OverlayDomain::planar ? exact_edge_parameter(m, node, side)
                                                  : exact_sphere_edge_parameter(m, node, side);
      Halfedge_index h(place.index);
      if (mesh.is_border(h)) h = mesh.opposite(h);
      return over_face(mesh, mesh.face(h), {place.corners[0], place.corners[1], place.corners[1]}, {Q(1) - t, t, 0});
    }
    case MeshPlace::Kind::face: {
      std::array<Q, 3> w;
      if (domain == OverlayDomain::planar) {
        // The vertex of the other mesh inside this face: its own domain point.
        const MeshPlace& there = side == 0 ? node.on_b : node.on_a;
        const Point_2& p = (side == 0 ? m.uv_b : m.uv_a)[there.corners[0]];
        w = exact_face_weights(m, place, side, p);
      } else {
        w = exact_sphere_face_weights(m, place, side, exact_direction(m, node));
      }
      return over_face(mesh, Face_index(place.index), place.corners, w);
    }
  }
  throw PreconditionError("add_overlay: unknown place kind");
}

// Which corner of its face_at face a vertex is (the place of a vertex of an identity
// refinement: weight 1 there).
std::pair<Face_index, int> vertex_corner(const Mesh& mesh, Vertex_index v) {
  const Face_index f = face_at(mesh, v);
  const auto c = face_corners(f, mesh);
  return {f, c[0] == v ? 0 : c[1] == v ? 1 : 2};
}

// The place of tessellated vertex v in the original mesh.
ExactSurfacePoint::InFace refined_vertex_place(const Refinement& refine, const Mesh& mesh, Vertex_index v) {
  if (!refine.identity) return refine.vertex_place.at(v.idx());
  const auto [f, k] = vertex_corner(mesh, v);
  ExactSurfacePoint::InFace place{f, {0, 0, 0}};
  place.weights[k] = 1;
  return place;
}

// Carries a place of a tessellated mesh to its original mesh.
ExactSurfacePoint::InFace to_original(const ExactSurfacePoint::InFace& place, const Mesh& mesh,
                                      const Refinement& refine, const std::vector<Triangle>& original_triangles) {
  ExactSurfacePoint::InFace out{Face_index(refine.face_original.at(place.face.idx())), {0, 0, 0}};
  const auto corners = face_corners(place.face, mesh);
  for (int i = 0; i < 3; ++i)
    if (CGAL::sign(place.weights[i]) != 0)
      add_scaled(out, refined_vertex_place(refine, mesh, corners[i]), place.weights[i], original_triangles);
  return out;
}

// A refinement's vertex places with error-bounded weights (exact zeros stay exact).
struct BoundedPlace {
  std::uint32_t face = 0;
  std::array<BoundedReal, 3> weights;
};

std::vector<BoundedPlace> bounded_places(const Refinement& refine, const Mesh& mesh) {
  std::vector<BoundedPlace> out;
  if (refine.identity) {
    out.reserve(mesh.number_of_vertices());
    for (Vertex_index v : mesh.vertices()) {
      const auto [f, k] = vertex_corner(mesh, v);
      BoundedPlace p{static_cast<std::uint32_t>(f.idx()), {}};  // exact zeros
      p.weights[k] = BoundedReal::exact(1.0);
      out.push_back(p);
    }
    return out;
  }
  out.reserve(refine.vertex_place.size());
  for (const ExactSurfacePoint::InFace& p : refine.vertex_place)
    out.push_back({static_cast<std::uint32_t>(p.face.idx()),
                   {BoundedReal::of(p.weights[0]), BoundedReal::of(p.weights[1]), BoundedReal::of(p.weights[2])}});
  return out;
}

void accumulate(BoundedReal& sum, const BoundedReal& term) { sum = sum.is_exact_zero() ? term : sum + term; }
bool is_one(const BoundedReal& x) { return x.hi == 1.0 && x.lo == 0.0 && x.error == 0.0; }

// The filtered path of to_original(place_on_tessellated(...)) for a planar overlay: the
// same steps on error-bounded weights, then the canonical rounded place when the
// bounds prove it (MapBuilder's rounded_canonical_place); nothing otherwise.
std::optional<MapPlace> filtered_place(const MutualTessellation& m, const TessellationNode& node, int side,
                                       const Mesh& mesh, const Refinement& refine,
                                       const std::vector<BoundedPlace>& bounded,
                                       const std::vector<Triangle>& original_triangles) {
  const MeshPlace& place = side == 0 ? node.on_a : node.on_b;
  Face_index face;
  std::array<std::uint32_t, 3> ids{};
  std::array<BoundedReal, 3> given{};
  int count = 0;
  switch (place.kind) {
    case MeshPlace::Kind::vertex:
      face = face_at(mesh, Vertex_index(place.corners[0]));
      ids[0] = place.corners[0];
      given[0] = BoundedReal::exact(1.0);
      count = 1;
      break;
    case MeshPlace::Kind::edge: {
      Halfedge_index h(place.index);
      if (mesh.is_border(h)) h = mesh.opposite(h);
      face = mesh.face(h);
      const std::array<BoundedReal, 2> w = bounded_edge_weights(m, node, side);
      ids = {place.corners[0], place.corners[1], 0};
      given = {w[0], w[1], BoundedReal{}};
      count = 2;
      break;
    }
    case MeshPlace::Kind::face: {
      const MeshPlace& there = side == 0 ? node.on_b : node.on_a;
      const Point_2& p = (side == 0 ? m.uv_b : m.uv_a)[there.corners[0]];
      face = Face_index(place.index);
      ids = place.corners;
      given = bounded_face_weights(m, place, side, p);
      count = 3;
      break;
    }
  }
  // Over the tessellated face's corners (over_face), then carried to the original face
  // that holds it (to_original).
  const auto corners = face_corners(face, mesh);
  std::array<BoundedReal, 3> on_face{};
  for (int i = 0; i < count; ++i)
    for (int k = 0; k < 3; ++k)
      if (corners[k].idx() == ids[i]) accumulate(on_face[k], given[i]);
  const std::uint32_t original = refine.face_original.at(face.idx());
  const Triangle& frame = original_triangles.at(original);
  std::array<BoundedReal, 3> out{};
  for (int i = 0; i < 3; ++i) {
    if (on_face[i].is_exact_zero()) continue;
    if (!on_face[i].certainly_positive()) return std::nullopt;
    const BoundedPlace& p = bounded.at(corners[i].idx());
    const Triangle& from = original_triangles.at(p.face);
    for (int j = 0; j < 3; ++j) {
      if (p.weights[j].is_exact_zero()) continue;
      const auto slot = std::find(frame.begin(), frame.end(), from[j]);
      if (slot == frame.end()) return std::nullopt;  // the exact path names the error
      // Products by an exact one are skipped, so that an exact place stays exact (its
      // rounding is then decided even at a tie, which places such as 1 - t often are).
      const BoundedReal& w = on_face[i];
      const BoundedReal term = is_one(w) ? p.weights[j] : is_one(p.weights[j]) ? w : w * p.weights[j];
      accumulate(out[slot - frame.begin()], term);
    }
  }
  return rounded_canonical_place(original, out, original_triangles);
}

}  // namespace

ExactSurfacePoint::InFace exact_place(const SurfacePoint& point, const Mesh& mesh) {
  if (const auto* v = std::get_if<SurfacePoint::OnVertex>(&point.where)) {
    const std::uint32_t id = v->vertex.idx();
    return over_face(mesh, face_at(mesh, v->vertex), {id, id, id}, {1, 0, 0});
  }
  if (const auto* e = std::get_if<SurfacePoint::OnEdge>(&point.where)) {
    Halfedge_index h = e->halfedge;
    const std::uint32_t from = mesh.source(h).idx(), to = mesh.target(h).idx();
    if (mesh.is_border(h)) h = mesh.opposite(h);
    const Q t(e->t);
    return over_face(mesh, mesh.face(h), {from, to, to}, {Q(1) - t, t, 0});
  }
  const auto& f = std::get<SurfacePoint::InFace>(point.where);
  const auto c = face_corners(f.face, mesh);
  const Q sum = Q(f.weights[0]) + Q(f.weights[1]) + Q(f.weights[2]);
  return over_face(mesh, f.face, {c[0].idx(), c[1].idx(), c[2].idx()},
                   {Q(f.weights[0]) / sum, Q(f.weights[1]) / sum, Q(f.weights[2]) / sum});
}

Refinement identity_refinement(const Mesh& mesh) {
  Refinement out;
  out.identity = true;
  out.face_original.reserve(mesh.number_of_faces());
  for (Face_index f : mesh.faces()) out.face_original.push_back(static_cast<std::uint32_t>(f.idx()));
  return out;
}

std::vector<std::uint32_t> add_overlay(MapBuilder& builder, const MutualTessellation& m, OverlayDomain domain,
                                       const Mesh& mesh_a, const Refinement& refine_a, const Mesh& mesh_b,
                                       const Refinement& refine_b, std::uint32_t tag, bool filtered) {
  const std::vector<Triangle>& original_a = builder.triangles_a();
  const std::vector<Triangle>& original_b = builder.triangles_b();
  std::vector<std::uint32_t> index;
  index.reserve(m.nodes.size());
  // The filtered path first (planar overlays); the exact one for every node whose
  // bounds prove nothing, and for sphere overlays.
  const bool use_filter = filtered && domain == OverlayDomain::planar;
  // A node's filtered place on one side depends on nothing else, so the two sides are
  // computed at once for large overlays; the builder takes them in node order, so the
  // map is the same either way.
  std::vector<std::optional<MapPlace>> filtered_a, filtered_b;
  if (use_filter) {
    const auto places_on = [&](int side) {
      const Mesh& mesh = side == 0 ? mesh_a : mesh_b;
      const Refinement& refine = side == 0 ? refine_a : refine_b;
      const std::vector<BoundedPlace> bounded = bounded_places(refine, mesh);
      std::vector<std::optional<MapPlace>> out;
      out.reserve(m.nodes.size());
      for (const TessellationNode& node : m.nodes)
        out.push_back(filtered_place(m, node, side, mesh, refine, bounded, side == 0 ? original_a : original_b));
      return out;
    };
    run_both(m.nodes.size(), [&] { filtered_a = places_on(0); }, [&] { filtered_b = places_on(1); });
  }
  for (std::size_t n = 0; n < m.nodes.size(); ++n) {
    const TessellationNode& node = m.nodes[n];
    if (use_filter && filtered_a[n] && filtered_b[n]) {
      index.push_back(builder.add_node(MapNode{*filtered_a[n], *filtered_b[n]}));
      continue;
    }
    const ExactSurfacePoint::InFace a =
        to_original(place_on_tessellated(m, node, 0, domain, mesh_a), mesh_a, refine_a, original_a);
    const ExactSurfacePoint::InFace b =
        to_original(place_on_tessellated(m, node, 1, domain, mesh_b), mesh_b, refine_b, original_b);
    index.push_back(builder.add_node(a, b));
  }
  std::vector<std::uint32_t> cell;
  for (const TessellationCell& c : m.cells) {
    cell.clear();
    for (std::uint32_t node : m.nodes_of(c)) cell.push_back(index[node]);
    builder.add_cell(refine_a.face_original.at(c.face_a), refine_b.face_original.at(c.face_b), cell, tag);
  }
  return index;
}

InterSurfaceMap map_from_overlay(const MutualTessellation& m, OverlayDomain domain, const Mesh& mesh_a,
                                 const Mesh& mesh_b, std::string options_json, std::size_t* centroid_splits,
                                 std::vector<std::uint32_t>* node_of) {
  MapBuilder builder(mesh_points(mesh_a), mesh_triangles(mesh_a), mesh_points(mesh_b), mesh_triangles(mesh_b));
  std::size_t corners = 0;
  for (const TessellationCell& c : m.cells) corners += c.node_count;
  builder.reserve(m.nodes.size(), m.cells.size(), corners);
  std::vector<std::uint32_t> index =
      add_overlay(builder, m, domain, mesh_a, identity_refinement(mesh_a), mesh_b, identity_refinement(mesh_b));
  if (node_of) *node_of = std::move(index);
  InterSurfaceMap map = builder.finish(std::move(options_json));
  if (centroid_splits) *centroid_splits = builder.centroid_splits();
  return map;
}

}  // namespace ism
