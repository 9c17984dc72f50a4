#include "algorithms/overlay/overlay.h"

#include <CGAL/Kernel/global_functions.h>
#include <algorithm>
#include <queue>
#include <type_traits>

#include "algorithms/overlay/segment_trace.h"
#include "kernel/error.h"
#include "kernel/key_index_map.h"
#include "kernel/predicates.h"
#include "kernel/run_both.h"

namespace ism {
namespace {

// The refusal when a vertex of one mesh inside a face of the other is met by any piece
// but its own edges' (the placement of its pieces and their slots both detect it).
constexpr const char* vertex_met_by_other_edge =
    "overlay: a vertex inside a face of the other mesh is met by another edge (inconsistent input)";

constexpr std::uint32_t none = UINT32_MAX;

// Which mesh: 0 = A, 1 = B.
using Side = int;

// A mesh with one point per vertex: a planar map (Point_2) or a sphere map (Point_3).
template <class Point>
struct Embedded {
  const Mesh& mesh;
  const std::vector<Point>& points;
};

MeshElement trace_between(const Mesh& m, const std::vector<Point_2>& uv, const Point_2& p, const Point_2& q,
                          const MeshElement& start, TraceBuffers& out, const std::optional<MeshElement>& end) {
  return trace_segment(m, uv, p, q, start, out, end);
}
MeshElement trace_between(const Mesh& m, const std::vector<Point_3>& xyz, const Point_3& p, const Point_3& q,
                          const MeshElement& start, TraceBuffers& out, const std::optional<MeshElement>& end) {
  return trace_arc(m, xyz, p, q, start, out, end);
}
// Whether p -> q has no segment (or arc) to trace; the tracers refuse it.
bool no_segment(const Point_2& p, const Point_2& q) { return p == q; }
bool no_segment(const Point_3& p, const Point_3& q) { return CGAL::collinear(Point_3(CGAL::ORIGIN), p, q); }
MeshElement locate_seed(const Mesh& m, const std::vector<Point_2>& uv, const Point_2& p) {
  return locate_by_walk(m, uv, p);
}
MeshElement locate_seed(const Mesh& m, const std::vector<Point_3>& xyz, const Point_3& p) {
  return locate_on_sphere_by_scan(m, xyz, p);
}

// The traces of every edge of one mesh through the other, in flat buffers.
struct Traces {
  std::vector<MeshElement> place_in_other;  // per vertex
  struct Edge {
    Halfedge_index h;  // traced from source(h) to target(h)
    std::uint32_t first_station, first_piece;
  };
  std::vector<Edge> edges;  // plus a sentinel with the buffers' sizes
  TraceBuffers buffers;
};

// Locates every vertex of `from` in `in` and traces every edge of `from` once,
// walking from an endpoint whose place is known (breadth first, one scan per
// connected component to seed it).
template <class Point>
Traces trace_all(const Embedded<Point>& from, const Embedded<Point>& in) {
  Traces traces;
  const Mesh& m = from.mesh;
  traces.place_in_other.assign(m.number_of_vertices(), MeshElement{});
  traces.edges.reserve(m.number_of_edges() + 1);
  traces.buffers.pieces.reserve(2 * m.number_of_edges());
  traces.buffers.stations.reserve(m.number_of_edges());
  std::vector<bool> known(m.number_of_vertices(), false), traced(m.number_of_edges(), false);
  std::queue<Vertex_index> queue;
  for (Vertex_index seed : m.vertices()) {
    if (known[seed.idx()]) continue;
    traces.place_in_other[seed.idx()] = locate_seed(in.mesh, in.points, from.points[seed.idx()]);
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
        traces.edges.push_back({h, static_cast<std::uint32_t>(traces.buffers.stations.size()),
                                static_cast<std::uint32_t>(traces.buffers.pieces.size())});
        const MeshElement& start = traces.place_in_other[u.idx()];
        if (known[w.idx()]) {
          const MeshElement& end = traces.place_in_other[w.idx()];
          if (start.kind == MeshElement::Kind::face && end == start && !no_segment(from.points[u.idx()], from.points[w.idx()])) {
            // Both ends strictly inside one face, which is convex: the edge is one piece
            // inside it, crossing nothing (what the trace would find, without its tests;
            // an edge of no length is left to the tracer, which refuses it).
            traces.buffers.pieces.push_back(start);
          } else {  // the walk stops on reaching a known face without testing the end
            trace_between(in.mesh, in.points, from.points[u.idx()], from.points[w.idx()], start, traces.buffers, end);
          }
          continue;
        }
        traces.place_in_other[w.idx()] = trace_between(in.mesh, in.points, from.points[u.idx()], from.points[w.idx()],
                                                       start, traces.buffers, std::nullopt);
        known[w.idx()] = true;
        queue.push(w);
      }
    }
  }
  traces.edges.push_back({Halfedge_index(), static_cast<std::uint32_t>(traces.buffers.stations.size()),
                          static_cast<std::uint32_t>(traces.buffers.pieces.size())});
  return traces;
}

// One edge of the refinement, from -> to, with what it lies on in each mesh: along a
// halfedge pointing from -> to, or inside a face (the face's index with inside_bit).
// Its carrier is the original edge whose trace made it, which runs from -> to, on A
// unless the piece lies inside a face of A; that halfedge is what it lies on there.
// Sixteen bytes: the cells' walk and the nodes' ordering read nothing else, and are
// bound by memory.
constexpr std::uint32_t inside_bit = 0x80000000u;

struct Piece {
  std::uint32_t from = 0, to = 0;
  std::array<std::uint32_t, 2> on{none, none};

  bool inside(Side s) const { return on[s] != none && (on[s] & inside_bit) != 0; }
  Side carrier_side() const { return inside(0) ? 1 : 0; }
  std::uint32_t carrier() const { return on[carrier_side()]; }  // a halfedge of that side
};

std::uint64_t pair_key(std::uint32_t a, std::uint32_t b) { return (static_cast<std::uint64_t>(a) << 32) | b; }

template <class Point>
class Builder {
 public:
  static constexpr bool planar = std::is_same_v<Point, Point_2>;
  Builder(const Embedded<Point>& a, const Embedded<Point>& b) : e_{&a, &b} {}

  MutualTessellation build() {
    for (Side s : {0, 1}) {
      if (mesh(s).number_of_halfedges() >= inside_bit - 1) throw PreconditionError("overlay: mesh too large (2^31 halfedges)");
    }
    if constexpr (planar) {
      out_.uv_a = e_[0]->points;
      out_.uv_b = e_[1]->points;
    } else {
      out_.sphere_a = e_[0]->points;
      out_.sphere_b = e_[1]->points;
    }
    // A's edges through B and B's through A read only the two embeddings: traced at
    // once when there is enough to trace (the same traces either way). The vertex
    // nodes' ids and A's pieces need only A's traces, so they are made beside B's
    // tracing; B's pieces meet A's crossings and come after.
    Traces ta, tb;
    run_both(
        mesh(0).number_of_edges() + mesh(1).number_of_edges(),
        [&] {
          ta = trace_all(*e_[0], *e_[1]);
          make_vertex_nodes(ta);
          // Every traced piece adds at most one piece (shared ones only once): reserving
          // A's now and B's once they are traced reallocates at most once, and the part
          // left unused is never touched.
          pieces_.reserve(ta.buffers.pieces.size());
          crossing_of_.reserve(ta.buffers.stations.size());
          add_pieces(ta, 0);
        },
        [&] { tb = trace_all(*e_[1], *e_[0]); });
    place_b_vertex_nodes(tb);
    pieces_.reserve(pieces_.size() + tb.buffers.pieces.size());
    add_pieces(tb, 1);
    trace_cells();
    out_.edges = pieces_.size();
    return std::move(out_);
  }

 private:
  const Mesh& mesh(Side s) const { return e_[s]->mesh; }
  const std::vector<Point>& uv(Side s) const { return e_[s]->points; }

  // The element with its corners on side s.
  MeshPlace place_of(Side s, const MeshElement& element) const {
    MeshPlace result;
    static_cast<MeshElement&>(result) = element;
    switch (element.kind) {
      case MeshElement::Kind::vertex: result.corners = {element.index, element.index, element.index}; break;
      case MeshElement::Kind::edge: {
        const Halfedge_index h(element.index);
        result.corners = {mesh(s).source(h).idx(), mesh(s).target(h).idx(), none};
        break;
      }
      case MeshElement::Kind::face: {
        const auto c = face_corners(Face_index(element.index), mesh(s));
        result.corners = {c[0].idx(), c[1].idx(), c[2].idx()};
        break;
      }
    }
    return result;
  }

  MeshPlace vertex_place(Side s, std::uint32_t v) const { return place_of(s, {MeshElement::Kind::vertex, v}); }

  std::uint32_t add_node(const TessellationNode& node) {
    out_.nodes.push_back(node);
    return static_cast<std::uint32_t>(out_.nodes.size() - 1);
  }

  // The nodes of A's vertices, then of B's vertices that no A vertex lies on, from A's
  // traces alone: the latter's places on A are left for place_b_vertex_nodes.
  void make_vertex_nodes(const Traces& ta) {
    out_.node_of_a_vertex.assign(mesh(0).number_of_vertices(), none);
    out_.node_of_b_vertex.assign(mesh(1).number_of_vertices(), none);
    out_.nodes.reserve(mesh(0).number_of_vertices() + mesh(1).number_of_vertices() + ta.buffers.stations.size());
    for (Vertex_index v : mesh(0).vertices()) {
      const MeshPlace on_b = place_of(1, ta.place_in_other[v.idx()]);
      out_.a_vertex_in_b.push_back(on_b);
      const std::uint32_t id = add_node({vertex_place(0, v.idx()), on_b});
      out_.node_of_a_vertex[v.idx()] = id;
      if (on_b.kind == MeshPlace::Kind::vertex) out_.node_of_b_vertex[on_b.index] = id;
    }
    for (Vertex_index v : mesh(1).vertices())
      if (out_.node_of_b_vertex[v.idx()] == none)  // else an A vertex lies on it
        out_.node_of_b_vertex[v.idx()] = add_node({MeshPlace{}, vertex_place(1, v.idx())});
    first_crossing_ = out_.nodes.size();  // every later node is a crossing (crossing_node)
  }

  // The places on A of B's vertices (B's traces): a B vertex lies on an A vertex exactly
  // when that A vertex lies on it.
  void place_b_vertex_nodes(const Traces& tb) {
    for (Vertex_index v : mesh(1).vertices()) {
      const MeshPlace on_a = place_of(0, tb.place_in_other[v.idx()]);
      out_.b_vertex_in_a.push_back(on_a);
      // Shared with an A vertex: its node is one of the first, A's vertices'.
      const std::uint32_t node = out_.node_of_b_vertex[v.idx()];
      const bool shared = node < mesh(0).number_of_vertices(), on_a_vertex = on_a.kind == MeshPlace::Kind::vertex;
      if (shared != on_a_vertex || (shared && out_.node_of_a_vertex[on_a.index] != node))
        throw PreconditionError("overlay_planar: vertex location is not symmetric (inconsistent input)");
      if (!shared) out_.nodes[node].on_a = on_a;
    }
  }

  // The node where A-halfedge ha and B-halfedge hb cross (created on first sight).
  std::uint32_t crossing_node(Halfedge_index ha, Halfedge_index hb) {
    const std::uint64_t key = pair_key(mesh(0).edge(ha).idx(), mesh(1).edge(hb).idx());
    const auto [node, inserted] = crossing_of_.try_emplace(key, static_cast<std::uint32_t>(out_.nodes.size()));
    if (inserted) {
      add_node({place_of(0, {MeshElement::Kind::edge, ha.idx()}), place_of(1, {MeshElement::Kind::edge, hb.idx()})});
      crossed_b_.push_back(hb.idx());
      ++out_.crossings;
    }
    return node;
  }

  std::uint32_t node_of_vertex(Side s, std::uint32_t v) const {
    return s == 0 ? out_.node_of_a_vertex[v] : out_.node_of_b_vertex[v];
  }

  // Splits every traced edge of mesh s at its stations into pieces of the refinement.
  void add_pieces(const Traces& traces, Side s) {
    const Side other = 1 - s;
    for (std::size_t e = 0; e + 1 < traces.edges.size(); ++e) {
      const Halfedge_index h = traces.edges[e].h;
      const std::uint32_t first = traces.edges[e].first_station, last = traces.edges[e + 1].first_station;
      const std::uint32_t first_piece = traces.edges[e].first_piece;
      std::uint32_t previous = node_of_vertex(s, mesh(s).source(h).idx());
      for (std::uint32_t k = first; k <= last; ++k) {
        std::uint32_t next;
        if (k == last) {
          next = node_of_vertex(s, mesh(s).target(h).idx());
        } else {
          const TraceStation& st = traces.buffers.stations[k];
          if (st.kind == MeshElement::Kind::vertex) {
            next = node_of_vertex(other, st.index);
          } else if (s == 0) {
            next = crossing_node(h, Halfedge_index(st.index));
          } else {
            const std::uint32_t* found = crossing_of_.find(pair_key(mesh(0).edge(Halfedge_index(st.index)).idx(), mesh(1).edge(h).idx()));
            if (found == nullptr) {
              throw PreconditionError("overlay_planar: a crossing seen from B was not seen from A (inconsistent input)");
            }
            next = *found;
          }
        }
        add_piece(previous, next, s, h, traces.buffers.pieces[first_piece + (k - first)], other);
        previous = next;
      }
    }
  }

  void add_piece(std::uint32_t from, std::uint32_t to, Side s, Halfedge_index h, const TracePiece& piece, Side other) {
    // Only a piece along an edge of the other mesh can be met again, from that mesh
    // (the tracing decides "along" exactly, from both sides alike); a piece inside a
    // face of the other mesh is new, and skips the table.
    const bool shared = piece.kind != MeshElement::Kind::face;
    const auto [index, inserted] =
        shared ? piece_of_.try_emplace(pair_key(std::min(from, to), std::max(from, to)),
                                       static_cast<std::uint32_t>(pieces_.size()))
               : std::pair<std::uint32_t, bool>{static_cast<std::uint32_t>(pieces_.size()), true};
    if (inserted) {
      // Every piece along an edge of A was made by A's tracing of that edge: B meets
      // it again here, so B adds only pieces inside faces of A (and the carrier is
      // A's halfedge wherever the piece lies along one).
      if (s == 1 && piece.kind != MeshElement::Kind::face) {
        throw PreconditionError("overlay_planar: a piece along an edge of A was not traced from A (inconsistent input)");
      }
      Piece p;
      p.from = from;
      p.to = to;
      pieces_.push_back(p);
    }
    Piece& p = pieces_[index];
    const bool same_way = (p.from == from);
    p.on[s] = (same_way ? h : mesh(s).opposite(h)).idx();
    if (piece.kind == MeshElement::Kind::face) {
      p.on[other] = piece.index | inside_bit;
    } else {
      const Halfedge_index g(piece.index);
      const std::uint32_t along = (same_way ? g : mesh(other).opposite(g)).idx();
      if (p.on[other] != none && p.on[other] != along) {
        throw PreconditionError("overlay_planar: a piece lies along two edges of one mesh (inconsistent input)");
      }
      p.on[other] = along;
    }
  }

  // The direction of a half-piece, as its carrier's original endpoints.
  std::pair<const Point*, const Point*> direction(std::uint32_t half_piece) const {
    const Piece& p = pieces_[half_piece / 2];
    const Side s = p.carrier_side();
    const Mesh& m = mesh(s);
    const Halfedge_index h(p.carrier());
    const Point* a = &uv(s)[m.source(h).idx()];
    const Point* b = &uv(s)[m.target(h).idx()];
    return (half_piece % 2 == 0) ? std::make_pair(a, b) : std::make_pair(b, a);
  }

  // Sorts the half-pieces leaving node v counterclockwise by their directions (up to
  // rotation: faces are traced from the cyclic order only), at the nodes that
  // place_around leaves to it.
  void sort_around(std::uint32_t v, std::vector<std::uint32_t>::iterator first, std::vector<std::uint32_t>::iterator last,
                   std::vector<int>& quadrants) const {
    const TessellationNode& node = out_.nodes[v];
    if constexpr (planar) {
      for (auto it = first; it != last; ++it) {
        const auto d = direction(*it);
        quadrants[*it] = direction_quadrant(*d.first, *d.second);
      }
      std::sort(first, last, [&](std::uint32_t x, std::uint32_t y) {
        if (quadrants[x] != quadrants[y]) return quadrants[x] < quadrants[y];
        const auto dx = direction(x), dy = direction(y);
        return before_in_quadrant(*dx.first, *dx.second, *dy.first, *dy.second);
      });
    } else {
      // Around a vertex: half-turns relative to the first direction, then exact
      // orientation inside each half.
      const Point_3& centre = node.on_a.kind == MeshPlace::Kind::vertex ? uv(0)[node.on_a.corners[0]] : uv(1)[node.on_b.corners[0]];
      const Point_3& reference = *direction(*first).second;
      const auto rank = [&](std::uint32_t hp) {
        const Point_3& x = *direction(hp).second;
        if (&x == &reference) return 0;
        const Orientation o = orientation_3_origin(centre, reference, x);
        return o == Orientation::positive ? 1 : (o == Orientation::zero ? 2 : 3);
      };
      std::sort(first, last, [&](std::uint32_t x, std::uint32_t y) {
        const int rx = rank(x), ry = rank(y);
        if (rx != ry) return rx < ry;
        return orientation_3_origin(centre, *direction(x).second, *direction(y).second) == Orientation::positive;
      });
    }
  }

  // Whether direction a -> b comes before c -> d counterclockwise, both in the same
  // half-open quadrant: a vertical direction opens its quadrant (pi/2 or 3 pi/2);
  // otherwise angles grow with the slope in every quadrant. Exact (Epick's filtered
  // slope comparison on the original endpoints).
  static bool before_in_quadrant(const Point_2& a, const Point_2& b, const Point_2& c, const Point_2& d) {
    const bool vertical_ab = a.x() == b.x(), vertical_cd = c.x() == d.x();
    if (vertical_ab || vertical_cd) return vertical_ab && !vertical_cd;
    return CGAL::compare_slope(Kernel::Segment_2(a, b), Kernel::Segment_2(c, d)) == CGAL::SMALLER;
  }

  // How the half-pieces leaving a node are put in counterclockwise order. Most nodes
  // need no comparison of directions, and their half-pieces are put in place while the
  // pieces are read in order (not by sorting each node's range afterwards, whose
  // reads of the pieces around a node, scattered in memory, took a fifth of an overlay):
  // - at a crossing, the four are placed counterclockwise from the A-edge's forward
  //   end: the B end on its left, its backward end, the B end on its right. The
  //   crossing was made while tracing the A-edge a0 -> a1, which records the
  //   B-halfedge it crosses from its right side to its left (segment_trace.h, decided
  //   there by exact orientations), so that halfedge's target b1 is the end on the left;
  // - at a vertex of one mesh strictly inside a face of the other, only its own edges
  //   leave, one piece each, and a valid embedding (the precondition: every face
  //   strictly counterclockwise, the domain covered once) keeps them in the mesh's
  //   rotation around the vertex, so each takes its halfedge's rank in that rotation;
  // - the nodes where the meshes meet in a vertex or along an edge are sorted by
  //   direction (sort_around).
  enum class Placement : std::uint8_t { by_direction, crossing, rotation_a, rotation_b };

  // Each node's placement; the rotation ranks of the halfedges leaving the vertices
  // placed by rotation (in rotation_rank_), in two halves at once for large overlays.
  std::vector<Placement> placements(const std::vector<std::uint32_t>& begin) {
    const std::size_t n = out_.nodes.size();
    std::vector<Placement> placement(n, Placement::crossing);
    for (Side s : {0, 1}) rotation_rank_[s].assign(mesh(s).number_of_halfedges(), 0);
    const auto place_vertex_nodes = [&](std::size_t first_node, std::size_t last_node) {
      for (std::size_t v = first_node; v < last_node; ++v) {
        const TessellationNode& node = out_.nodes[v];
        Side s;
        if (node.on_a.kind == MeshPlace::Kind::vertex && node.on_b.kind == MeshPlace::Kind::face) s = 0;
        else if (node.on_b.kind == MeshPlace::Kind::vertex && node.on_a.kind == MeshPlace::Kind::face) s = 1;
        else {
          placement[v] = Placement::by_direction;
          continue;
        }
        placement[v] = s == 0 ? Placement::rotation_a : Placement::rotation_b;
        const Mesh& m = mesh(s);
        std::uint32_t rank = 0;
        for_each_outgoing_ccw(m, Vertex_index(s == 0 ? node.on_a.index : node.on_b.index),
                              [&](Halfedge_index h) { rotation_rank_[s][h.idx()] = rank++; });
        // Its own edges, one piece each, and nothing else.
        if (rank != begin[v + 1] - begin[v]) {
          throw PreconditionError(vertex_met_by_other_edge);
        }
      }
    };
    run_both(first_crossing_, [&] { place_vertex_nodes(0, first_crossing_ / 2); },
             [&] { place_vertex_nodes(first_crossing_ / 2, first_crossing_); });
    return placement;
  }

  // Puts half-piece hp of piece p, leaving node v, in its slot of v's range of `around`
  // (see Placement); refuses two in one slot, which only inconsistent input can cause.
  void place_around(std::uint32_t hp, const Piece& p, std::uint32_t v, const std::vector<Placement>& placement,
                    const std::vector<std::uint32_t>& begin, std::vector<std::uint32_t>& fill,
                    std::vector<std::uint32_t>& around) const {
    const bool forward = hp % 2 == 0;  // leaving its carrier's way
    std::uint32_t rank = 0;
    switch (placement[v]) {
      case Placement::by_direction: around[fill[v]++] = hp; return;
      case Placement::crossing:
        if (begin[v + 1] - begin[v] != 4) throw PreconditionError("overlay: a crossing of two edges without four pieces (inconsistent input)");
        rank = p.carrier_side() == 0 ? (forward ? 0 : 2) : (forward == (p.carrier() == crossed_b_[v - first_crossing_]) ? 1 : 3);
        break;
      case Placement::rotation_a:
      case Placement::rotation_b: {
        const Side s = placement[v] == Placement::rotation_a ? 0 : 1;
        if (p.carrier_side() != s) throw PreconditionError(vertex_met_by_other_edge);
        const Halfedge_index c(p.carrier());  // runs from -> to
        rank = rotation_rank_[s][(forward ? c : mesh(s).opposite(c)).idx()];
        break;
      }
    }
    if (rank >= begin[v + 1] - begin[v]) throw PreconditionError("overlay: a piece leaves a node it does not start at (inconsistent input)");
    std::uint32_t& slot = around[begin[v] + rank];
    if (slot != none) throw PreconditionError("overlay: two pieces leave a node the same way (inconsistent input)");
    slot = hp;
  }

  // Outgoing half-pieces (2 * piece + 0 for from -> to, + 1 for to -> from) of every
  // node, sorted counterclockwise in one flat array; faces are then traced with the
  // face on the left: next(h) is the half-piece before twin(h) counterclockwise.
  void trace_cells() {
    const std::size_t n = out_.nodes.size();
    std::vector<std::uint32_t> begin(n + 1, 0);
    for (const Piece& p : pieces_) {
      ++begin[p.from + 1];
      ++begin[p.to + 1];
    }
    for (std::size_t i = 0; i < n; ++i) begin[i + 1] += begin[i];
    const std::vector<Placement> placement = placements(begin);
    std::vector<std::uint32_t> around(begin[n], none), fill(begin.begin(), begin.end() - 1);
    for (std::uint32_t i = 0; i < pieces_.size(); ++i) {
      const Piece& p = pieces_[i];
      place_around(2 * i, p, p.from, placement, begin, fill, around);
      place_around(2 * i + 1, p, p.to, placement, begin, fill, around);
    }
    std::vector<std::uint32_t> position(2 * pieces_.size());
    // Quadrants of the half-pieces leaving the vertex nodes sorted by slopes (written by
    // sort_around; every half-piece leaves exactly one node).
    std::vector<int> quadrants;
    if constexpr (planar) quadrants.resize(2 * pieces_.size());
    // Each node touches only its own range of `around` and its own half-pieces'
    // entries, so the nodes are ordered in two halves at once for large overlays.
    const auto order_nodes = [&](std::size_t first_node, std::size_t last_node) {
      for (std::size_t v = first_node; v < last_node; ++v) {
        if (placement[v] == Placement::by_direction && begin[v + 1] > begin[v]) {
          sort_around(static_cast<std::uint32_t>(v), around.begin() + begin[v], around.begin() + begin[v + 1], quadrants);
        }
        for (std::uint32_t k = begin[v]; k < begin[v + 1]; ++k) position[around[k]] = k;
      }
    };
    run_both(n, [&] { order_nodes(0, n / 2); }, [&] { order_nodes(n / 2, n); });
    std::vector<bool> used(2 * pieces_.size(), false);
    // Euler: about E - V + 1 cells, whose node lists hold each half-piece's tail once
    // (less the outer face's).
    if (pieces_.size() > n) out_.cells.reserve(pieces_.size() - n + 2);
    out_.cell_nodes.reserve(2 * pieces_.size());
    std::vector<std::uint32_t>& nodes = out_.cell_nodes;  // the walked cell's nodes are appended, and dropped for the outer face
    for (std::uint32_t start = 0; start < 2 * pieces_.size(); ++start) {
      if (used[start]) continue;
      const std::size_t first_node = nodes.size();
      std::array<std::uint32_t, 2> face{none, none};
      bool outside = false;
      std::uint32_t hp = start;
      do {
        used[hp] = true;
        const Piece& p = pieces_[hp / 2];
        nodes.push_back(hp % 2 == 0 ? p.from : p.to);
        // A cell of the covered domain lies in one face of each mesh, and every piece
        // around it says the same (the precondition); the outer face is outside both.
        // So each side is read until it is known, which spares most of the meshes'
        // halfedge reads of a walk that waits on memory.
        for (Side s : {0, 1}) {
          if (face[s] != none || outside) continue;
          if (p.inside(s)) {
            face[s] = p.on[s] & ~inside_bit;
          } else if (p.on[s] != none) {
            const Halfedge_index g = (hp % 2 == 0) ? Halfedge_index(p.on[s]) : mesh(s).opposite(Halfedge_index(p.on[s]));
            if (mesh(s).is_border(g)) outside = true;
            else face[s] = mesh(s).face(g).idx();
          }
        }
        const std::uint32_t v = hp % 2 == 0 ? p.to : p.from;  // the head
        const std::uint32_t twin = hp ^ 1u;
        const std::uint32_t k = position[twin];
        hp = around[k == begin[v] ? begin[v + 1] - 1 : k - 1];
      } while (hp != start);
      if (outside || face[0] == none || face[1] == none) {  // the outer face
        nodes.resize(first_node);
        continue;
      }
      TessellationCell cell;
      cell.first_node = static_cast<std::uint32_t>(first_node);
      cell.node_count = static_cast<std::uint32_t>(nodes.size() - first_node);
      cell.face_a = face[0];
      cell.face_b = face[1];
      out_.cells.push_back(cell);
    }
  }

  std::array<const Embedded<Point>*, 2> e_;
  MutualTessellation out_;
  std::vector<Piece> pieces_;
  std::size_t first_crossing_ = 0;        // nodes from here on are crossings
  std::vector<std::uint32_t> crossed_b_;  // per crossing, the B-halfedge its A-edge crosses from right to left
  std::array<std::vector<std::uint32_t>, 2> rotation_rank_;  // per halfedge (see placements)
  KeyIndexMap piece_of_;     // node pair (lower first) -> piece
  KeyIndexMap crossing_of_;  // (edge of A, edge of B) -> crossing node
};

}  // namespace

MutualTessellation overlay_planar(const PlanarEmbedding& a, const PlanarEmbedding& b) {
  const Embedded<Point_2> ea{a.mesh, a.uv}, eb{b.mesh, b.uv};
  return Builder<Point_2>(ea, eb).build();
}

MutualTessellation overlay_sphere(const SphereEmbedding& a, const SphereEmbedding& b) {
  const Embedded<Point_3> ea{a.mesh, a.xyz}, eb{b.mesh, b.xyz};
  return Builder<Point_3>(ea, eb).build();
}

}  // namespace ism
