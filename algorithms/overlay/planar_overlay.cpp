#include "algorithms/overlay/planar_overlay.h"

#include <algorithm>
#include <map>
#include <queue>
#include <unordered_map>

#include "algorithms/overlay/segment_trace.h"
#include "kernel/error.h"
#include "kernel/predicates.h"

namespace ism {
namespace {

constexpr std::uint32_t none = UINT32_MAX;

// Which mesh: 0 = A, 1 = B.
using Side = int;

// One edge of the refinement, with what it lies on in each mesh: along an edge
// (directed halfedge, matching the refinement edge's from -> to) or inside a face.
struct Piece {
  std::uint32_t from = 0, to = 0;
  std::array<std::uint32_t, 2> along{none, none};   // halfedge of A / of B it runs along
  std::array<std::uint32_t, 2> inside{none, none};  // face of A / of B containing it
  // The direction's carrier: an original edge (side, halfedge) whose direction equals
  // from -> to.
  Side carrier_side = 0;
  std::uint32_t carrier = 0;
};

struct Traces {
  std::vector<Place> place_in_other;                          // per vertex
  std::vector<std::pair<Halfedge_index, SegmentTrace>> edges;  // one trace per edge
};

// Locates every vertex of `from` in `in` and traces every edge of `from` once,
// walking from an endpoint whose place is known (breadth first over `from`).
Traces trace_all(const PlanarEmbedding& from, const PlanarEmbedding& in) {
  Traces traces;
  const Mesh& m = from.mesh;
  traces.place_in_other.assign(m.number_of_vertices(), Place{});
  std::vector<bool> known(m.number_of_vertices(), false), traced(m.number_of_edges(), false);
  std::queue<Vertex_index> queue;
  for (Vertex_index seed : m.vertices()) {
    if (known[seed.idx()]) continue;  // one seed per component
    traces.place_in_other[seed.idx()] = locate_by_scan(in.mesh, in.uv, from.uv[seed.idx()]);
    known[seed.idx()] = true;
    queue.push(seed);
    while (!queue.empty()) {
      const Vertex_index u = queue.front();
      queue.pop();
      for (Halfedge_index h : CGAL::halfedges_around_source(u, m)) {
        const Edge_index e = m.edge(h);
        if (traced[e.idx()]) continue;
        traced[e.idx()] = true;
        const Vertex_index w = m.target(h);
        SegmentTrace trace = trace_segment(in.mesh, in.uv, from.uv[u.idx()], from.uv[w.idx()],
                                           traces.place_in_other[u.idx()]);
        if (!known[w.idx()]) {
          traces.place_in_other[w.idx()] = trace.end;
          known[w.idx()] = true;
          queue.push(w);
        }
        traces.edges.emplace_back(h, std::move(trace));
      }
    }
  }
  return traces;
}

class Builder {
 public:
  Builder(const PlanarEmbedding& a, const PlanarEmbedding& b) : e_{&a, &b} {}

  MutualTessellation build() {
    const Traces ta = trace_all(*e_[0], *e_[1]);
    const Traces tb = trace_all(*e_[1], *e_[0]);
    make_vertex_nodes(ta, tb);
    add_pieces(ta, 0);
    add_pieces(tb, 1);
    trace_cells();
    out_.edges = pieces_.size();
    return std::move(out_);
  }

 private:
  const Mesh& mesh(Side s) const { return e_[s]->mesh; }
  const std::vector<Point_2>& uv(Side s) const { return e_[s]->uv; }

  // Exact place of point p (a vertex of the other mesh) in mesh s.
  MeshPlace exact_place(Side s, const Place& place, const Point_2& p) const {
    MeshPlace result;
    result.index = place.index;
    if (place.kind == Place::Kind::vertex) {
      result.kind = MeshPlace::Kind::vertex;
    } else if (place.kind == Place::Kind::edge) {
      result.kind = MeshPlace::Kind::edge;
      const Halfedge_index h(place.index);
      result.t = segment_parameter(uv(s)[mesh(s).source(h).idx()], uv(s)[mesh(s).target(h).idx()], p);
    } else {
      result.kind = MeshPlace::Kind::face;
      const auto c = face_corners(Face_index(place.index), mesh(s));
      const Point_2 &p0 = uv(s)[c[0].idx()], &p1 = uv(s)[c[1].idx()], &p2 = uv(s)[c[2].idx()];
      const Exact_rational whole = exact_det(p0, p1, p2);
      result.weights = {exact_det(p1, p2, p) / whole, exact_det(p2, p0, p) / whole, exact_det(p0, p1, p) / whole};
    }
    return result;
  }

  std::uint32_t add_node(TessellationNode node) {
    out_.nodes.push_back(std::move(node));
    return static_cast<std::uint32_t>(out_.nodes.size() - 1);
  }

  void make_vertex_nodes(const Traces& ta, const Traces& tb) {
    out_.node_of_a_vertex.assign(mesh(0).number_of_vertices(), none);
    out_.node_of_b_vertex.assign(mesh(1).number_of_vertices(), none);
    for (Vertex_index v : mesh(0).vertices()) {
      const Point_2& p = uv(0)[v.idx()];
      TessellationNode node;
      node.on_a.kind = MeshPlace::Kind::vertex;
      node.on_a.index = v.idx();
      node.on_b = exact_place(1, ta.place_in_other[v.idx()], p);
      node.u = p.x();
      node.v = p.y();
      out_.a_vertex_in_b.push_back(node.on_b);
      const std::uint32_t id = add_node(node);
      out_.node_of_a_vertex[v.idx()] = id;
      if (node.on_b.kind == MeshPlace::Kind::vertex) out_.node_of_b_vertex[node.on_b.index] = id;
    }
    for (Vertex_index v : mesh(1).vertices()) {
      const Point_2& p = uv(1)[v.idx()];
      const MeshPlace on_a = exact_place(0, tb.place_in_other[v.idx()], p);
      out_.b_vertex_in_a.push_back(on_a);
      if (out_.node_of_b_vertex[v.idx()] != none) continue;  // shared with an A vertex
      if (on_a.kind == MeshPlace::Kind::vertex) {
        throw PreconditionError("overlay_planar: vertex location is not symmetric (inconsistent input)");
      }
      TessellationNode node;
      node.on_a = on_a;
      node.on_b.kind = MeshPlace::Kind::vertex;
      node.on_b.index = v.idx();
      node.u = p.x();
      node.v = p.y();
      out_.node_of_b_vertex[v.idx()] = add_node(node);
    }
  }

  // The node where A-edge ea and B-edge eb cross (created on first sight).
  std::uint32_t crossing_node(Halfedge_index ha, Halfedge_index hb, const Exact_rational& t_along_a) {
    const std::uint64_t key = (static_cast<std::uint64_t>(mesh(0).edge(ha).idx()) << 32) | mesh(1).edge(hb).idx();
    const auto found = crossing_of_.find(key);
    if (found != crossing_of_.end()) return found->second;
    // Canonical halfedges: the even one of each edge.
    const Halfedge_index ca = mesh(0).halfedge(mesh(0).edge(ha)), cb = mesh(1).halfedge(mesh(1).edge(hb));
    const Point_2 &a0 = uv(0)[mesh(0).source(ca).idx()], &a1 = uv(0)[mesh(0).target(ca).idx()];
    const Point_2 &b0 = uv(1)[mesh(1).source(cb).idx()], &b1 = uv(1)[mesh(1).target(cb).idx()];
    TessellationNode node;
    node.on_a.kind = node.on_b.kind = MeshPlace::Kind::edge;
    node.on_a.index = ca.idx();
    node.on_b.index = cb.idx();
    node.on_a.t = (ca == ha) ? t_along_a : Exact_rational(1) - t_along_a;
    const Exact_rational d0 = exact_det(a0, a1, b0), d1 = exact_det(a0, a1, b1);
    node.on_b.t = d0 / (d0 - d1);
    const Exact_rational ax(a0.x()), ay(a0.y());
    node.u = ax + node.on_a.t * (Exact_rational(a1.x()) - ax);
    node.v = ay + node.on_a.t * (Exact_rational(a1.y()) - ay);
    const std::uint32_t id = add_node(std::move(node));
    crossing_of_.emplace(key, id);
    ++out_.crossings;
    return id;
  }

  std::uint32_t node_of_vertex(Side s, std::uint32_t v) const {
    return s == 0 ? out_.node_of_a_vertex[v] : out_.node_of_b_vertex[v];
  }

  // Splits every traced edge of mesh s at its stations into pieces of the refinement.
  void add_pieces(const Traces& traces, Side s) {
    const Side other = 1 - s;
    for (const auto& [h, trace] : traces.edges) {
      std::uint32_t previous = node_of_vertex(s, mesh(s).source(h).idx());
      for (std::size_t k = 0; k <= trace.stations.size(); ++k) {
        std::uint32_t next;
        if (k == trace.stations.size()) {
          next = node_of_vertex(s, mesh(s).target(h).idx());
        } else {
          const TraceStation& st = trace.stations[k];
          if (st.kind == Place::Kind::vertex) {
            next = node_of_vertex(other, st.index);
          } else if (s == 0) {
            next = crossing_node(h, Halfedge_index(st.index), st.t);
          } else {
            const std::uint64_t key = (static_cast<std::uint64_t>(mesh(0).edge(Halfedge_index(st.index)).idx()) << 32) |
                                      mesh(1).edge(h).idx();
            const auto found = crossing_of_.find(key);
            if (found == crossing_of_.end()) {
              throw PreconditionError("overlay_planar: a crossing seen from B was not seen from A (inconsistent input)");
            }
            next = found->second;
          }
        }
        const TracePiece& piece = trace.pieces[k];
        add_piece(previous, next, s, h, piece, other);
        previous = next;
      }
    }
  }

  void add_piece(std::uint32_t from, std::uint32_t to, Side s, Halfedge_index h, const TracePiece& piece, Side other) {
    const std::uint64_t key = (static_cast<std::uint64_t>(std::min(from, to)) << 32) | std::max(from, to);
    auto [it, inserted] = piece_of_.try_emplace(key, static_cast<std::uint32_t>(pieces_.size()));
    if (inserted) {
      Piece p;
      p.from = from;
      p.to = to;
      p.carrier_side = s;
      p.carrier = h.idx();
      pieces_.push_back(p);
    }
    Piece& p = pieces_[it->second];
    const bool same_way = (p.from == from);
    // Record along/inside relative to p's own direction.
    const Halfedge_index along_h = same_way ? h : mesh(s).opposite(h);
    p.along[s] = along_h.idx();
    if (piece.kind == Place::Kind::face) {
      p.inside[other] = piece.index;
    } else {
      const Halfedge_index g(piece.index);
      p.along[other] = (same_way ? g : mesh(other).opposite(g)).idx();
    }
  }

  // The direction of a half-piece, as its carrier's original endpoints: a piece is
  // made by its carrier's own trace, so the carrier halfedge runs from -> to.
  std::pair<Point_2, Point_2> direction(const Piece& p, bool reversed) const {
    const Mesh& m = mesh(p.carrier_side);
    const Halfedge_index h(p.carrier);
    const Point_2& a = uv(p.carrier_side)[m.source(h).idx()];
    const Point_2& b = uv(p.carrier_side)[m.target(h).idx()];
    return reversed ? std::make_pair(b, a) : std::make_pair(a, b);
  }

  static int quadrant(const Point_2& a, const Point_2& b) {
    const CGAL::Comparison_result dx = CGAL::compare(b.x(), a.x()), dy = CGAL::compare(b.y(), a.y());
    if (dy == CGAL::EQUAL) return dx == CGAL::LARGER ? 0 : 2;
    if (dy == CGAL::LARGER) return dx == CGAL::LARGER ? 0 : 1;
    return dx == CGAL::SMALLER ? 2 : 3;
  }

  // Sign of (b - a) x (d - c), exactly.
  static int cross_sign(const Point_2& a, const Point_2& b, const Point_2& c, const Point_2& d) {
    const Exact_rational v = (Exact_rational(b.x()) - Exact_rational(a.x())) * (Exact_rational(d.y()) - Exact_rational(c.y())) -
                             (Exact_rational(b.y()) - Exact_rational(a.y())) * (Exact_rational(d.x()) - Exact_rational(c.x()));
    return v > 0 ? 1 : (v < 0 ? -1 : 0);
  }

  // Outgoing half-pieces of every node sorted counterclockwise; a half-piece is
  // 2 * piece + (0: from -> to, 1: to -> from). Then faces are traced with the face on
  // the left: next(h) is the half-piece before twin(h) in counterclockwise order.
  void trace_cells() {
    std::vector<std::vector<std::uint32_t>> out(out_.nodes.size());
    for (std::uint32_t i = 0; i < pieces_.size(); ++i) {
      out[pieces_[i].from].push_back(2 * i);
      out[pieces_[i].to].push_back(2 * i + 1);
    }
    std::vector<std::uint32_t> position(2 * pieces_.size());
    for (auto& around : out) {
      std::vector<std::pair<std::pair<Point_2, Point_2>, std::uint32_t>> keyed;
      for (std::uint32_t hp : around) keyed.push_back({direction(pieces_[hp / 2], hp % 2 == 1), hp});
      std::sort(keyed.begin(), keyed.end(), [](const auto& x, const auto& y) {
        const int qx = quadrant(x.first.first, x.first.second), qy = quadrant(y.first.first, y.first.second);
        if (qx != qy) return qx < qy;
        return cross_sign(x.first.first, x.first.second, y.first.first, y.first.second) > 0;
      });
      for (std::size_t k = 0; k < keyed.size(); ++k) {
        around[k] = keyed[k].second;
        position[keyed[k].second] = static_cast<std::uint32_t>(k);
      }
    }
    const auto head = [&](std::uint32_t hp) { return hp % 2 == 0 ? pieces_[hp / 2].to : pieces_[hp / 2].from; };
    std::vector<bool> used(2 * pieces_.size(), false);
    for (std::uint32_t start = 0; start < 2 * pieces_.size(); ++start) {
      if (used[start]) continue;
      TessellationCell cell;
      std::uint32_t face_a = none, face_b = none;
      bool outside = false;
      std::uint32_t hp = start;
      do {
        used[hp] = true;
        const Piece& p = pieces_[hp / 2];
        cell.nodes.push_back(hp % 2 == 0 ? p.from : p.to);
        for (Side s : {0, 1}) {
          std::uint32_t f = none;
          if (p.inside[s] != none) {
            f = p.inside[s];
          } else if (p.along[s] != none) {
            const Halfedge_index g = (hp % 2 == 0) ? Halfedge_index(p.along[s]) : mesh(s).opposite(Halfedge_index(p.along[s]));
            if (mesh(s).is_border(g)) outside = true;
            else f = mesh(s).face(g).idx();
          }
          if (f != none) (s == 0 ? face_a : face_b) = f;
        }
        const std::uint32_t twin = hp ^ 1u;
        const std::uint32_t v = head(hp);
        const auto& around = out[v];
        hp = around[(position[twin] + around.size() - 1) % around.size()];
      } while (hp != start);
      if (outside || face_a == none || face_b == none) continue;  // the outer face
      cell.face_a = face_a;
      cell.face_b = face_b;
      out_.cells.push_back(std::move(cell));
    }
  }

  std::array<const PlanarEmbedding*, 2> e_;
  MutualTessellation out_;
  std::vector<Piece> pieces_;
  std::unordered_map<std::uint64_t, std::uint32_t> piece_of_;
  std::unordered_map<std::uint64_t, std::uint32_t> crossing_of_;
};

}  // namespace

MutualTessellation overlay_planar(const PlanarEmbedding& a, const PlanarEmbedding& b) { return Builder(a, b).build(); }

}  // namespace ism
