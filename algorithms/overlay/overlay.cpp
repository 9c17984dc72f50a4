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
                          const MeshElement& start, TraceBuffers& out) {
  return trace_segment(m, uv, p, q, start, out);
}
MeshElement trace_between(const Mesh& m, const std::vector<Point_3>& xyz, const Point_3& p, const Point_3& q,
                          const MeshElement& start, TraceBuffers& out) {
  return trace_arc(m, xyz, p, q, start, out);
}
MeshElement locate_scan(const Mesh& m, const std::vector<Point_2>& uv, const Point_2& p) {
  return locate_by_scan(m, uv, p);
}
MeshElement locate_scan(const Mesh& m, const std::vector<Point_3>& xyz, const Point_3& p) {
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
    traces.place_in_other[seed.idx()] = locate_scan(in.mesh, in.points, from.points[seed.idx()]);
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
        const MeshElement end = trace_between(in.mesh, in.points, from.points[u.idx()], from.points[w.idx()],
                                              traces.place_in_other[u.idx()], traces.buffers);
        if (!known[w.idx()]) {
          traces.place_in_other[w.idx()] = end;
          known[w.idx()] = true;
          queue.push(w);
        }
      }
    }
  }
  traces.edges.push_back({Halfedge_index(), static_cast<std::uint32_t>(traces.buffers.stations.size()),
                          static_cast<std::uint32_t>(traces.buffers.pieces.size())});
  return traces;
}

// One edge of the refinement, from -> to, with what it lies on in each mesh: along a
// halfedge pointing from -> to, or inside a face. Its direction is that of its
// carrier: the original edge whose trace made it (which runs from -> to).
struct Piece {
  std::uint32_t from = 0, to = 0;
  std::array<std::uint32_t, 2> along{none, none};
  std::array<std::uint32_t, 2> inside{none, none};
  Side carrier_side = 0;
  std::uint32_t carrier = 0;
};

std::uint64_t pair_key(std::uint32_t a, std::uint32_t b) { return (static_cast<std::uint64_t>(a) << 32) | b; }

template <class Point>
class Builder {
 public:
  static constexpr bool planar = std::is_same_v<Point, Point_2>;
  Builder(const Embedded<Point>& a, const Embedded<Point>& b) : e_{&a, &b} {}

  MutualTessellation build() {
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
      Piece p;
      p.from = from;
      p.to = to;
      p.carrier_side = s;
      p.carrier = h.idx();
      pieces_.push_back(p);
    }
    Piece& p = pieces_[index];
    const bool same_way = (p.from == from);
    p.along[s] = (same_way ? h : mesh(s).opposite(h)).idx();
    if (piece.kind == MeshElement::Kind::face) {
      p.inside[other] = piece.index;
    } else {
      const Halfedge_index g(piece.index);
      p.along[other] = (same_way ? g : mesh(other).opposite(g)).idx();
    }
  }

  // The direction of a half-piece, as its carrier's original endpoints.
  std::pair<const Point*, const Point*> direction(std::uint32_t half_piece) const {
    const Piece& p = pieces_[half_piece / 2];
    const Mesh& m = mesh(p.carrier_side);
    const Halfedge_index h(p.carrier);
    const Point* a = &uv(p.carrier_side)[m.source(h).idx()];
    const Point* b = &uv(p.carrier_side)[m.target(h).idx()];
    return (half_piece % 2 == 0) ? std::make_pair(a, b) : std::make_pair(b, a);
  }

  // Sorts the half-pieces leaving node v counterclockwise (up to rotation: faces are
  // traced from the cyclic order only).
  void sort_around(std::uint32_t v, std::vector<std::uint32_t>::iterator first, std::vector<std::uint32_t>::iterator last,
                   std::vector<int>& quadrants) const {
    const TessellationNode& node = out_.nodes[v];
    if (node.is_crossing()) {
      // Counterclockwise from the A-edge's forward end: the B end on its left, its
      // backward end, the B end on its right. The crossing was made while tracing the
      // A-edge a0 -> a1, which records the B-halfedge it crosses from its right side to
      // its left (segment_trace.h, decided there by exact orientations), so that
      // halfedge's target b1 is the end on the left. (Most nodes of an overlay are
      // crossings; sorting them by slopes took a seventh of it.) A half-piece runs
      // its carrier's way when even; A's carrier here is a0 -> a1 itself, B's is the
      // crossed halfedge or its opposite.
      const auto rank = [&](std::uint32_t hp) {
        const Piece& p = pieces_[hp / 2];
        const bool forward = hp % 2 == 0;
        if (p.carrier_side == 0) return forward ? 0 : 2;
        return forward == (p.carrier == node.on_b.index) ? 1 : 3;
      };
      std::sort(first, last, [&](std::uint32_t x, std::uint32_t y) { return rank(x) < rank(y); });
      return;
    }
    if (order_by_rotation(node, first, last)) return;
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

  // A vertex of one mesh strictly inside a face of the other: only its own edges leave
  // its node, one piece each, and a valid embedding (the precondition: every face
  // strictly counterclockwise, the domain covered once) keeps them in the mesh's
  // rotation around the vertex, so that order is the counterclockwise one and no
  // direction is compared. (Sorting these by slopes took a tenth of an overlay.) False,
  // leaving the range alone, for every other node.
  bool order_by_rotation(const TessellationNode& node, std::vector<std::uint32_t>::iterator first,
                         std::vector<std::uint32_t>::iterator last) const {
    Side s;
    if (node.on_a.kind == MeshPlace::Kind::vertex && node.on_b.kind == MeshPlace::Kind::face) s = 0;
    else if (node.on_b.kind == MeshPlace::Kind::vertex && node.on_a.kind == MeshPlace::Kind::face) s = 1;
    else return false;
    const Mesh& m = mesh(s);
    const std::size_t degree = static_cast<std::size_t>(last - first);
    std::array<std::uint32_t, 32> order;  // the range's half-pieces in rotation order
    if (degree > order.size()) return false;  // rare: the slope sort handles any degree
    std::size_t placed = 0;
    for_each_outgoing_ccw(m, Vertex_index(s == 0 ? node.on_a.index : node.on_b.index), [&](Halfedge_index h) {
      const std::uint32_t edge = m.edge(h).idx();
      for (auto it = first; it != last; ++it) {
        const Piece& p = pieces_[*it / 2];
        if (p.carrier_side == s && m.edge(Halfedge_index(p.carrier)).idx() == edge) {
          order[placed++] = *it;  // each half-piece has one carrier edge: placed <= degree
          break;
        }
      }
    });
    if (placed != degree) return false;
    std::copy(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(placed), first);
    return true;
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
    std::vector<std::uint32_t> around(begin[n]), fill(begin.begin(), begin.end() - 1);
    for (std::uint32_t i = 0; i < pieces_.size(); ++i) {
      around[fill[pieces_[i].from]++] = 2 * i;
      around[fill[pieces_[i].to]++] = 2 * i + 1;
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
        if (begin[v + 1] > begin[v]) {
          sort_around(static_cast<std::uint32_t>(v), around.begin() + begin[v], around.begin() + begin[v + 1], quadrants);
        }
        for (std::uint32_t k = begin[v]; k < begin[v + 1]; ++k) position[around[k]] = k;
      }
    };
    run_both(n, [&] { order_nodes(0, n / 2); }, [&] { order_nodes(n / 2, n); });
    const auto head = [&](std::uint32_t hp) { return hp % 2 == 0 ? pieces_[hp / 2].to : pieces_[hp / 2].from; };
    std::vector<bool> used(2 * pieces_.size(), false);
    // Euler: about E - V + 1 cells, whose node lists hold each half-piece's tail once
    // (less the outer face's).
    if (pieces_.size() > n) out_.cells.reserve(pieces_.size() - n + 2);
    out_.cell_nodes.reserve(2 * pieces_.size());
    std::vector<std::uint32_t> nodes;
    for (std::uint32_t start = 0; start < 2 * pieces_.size(); ++start) {
      if (used[start]) continue;
      nodes.clear();
      std::array<std::uint32_t, 2> face{none, none};
      bool outside = false;
      std::uint32_t hp = start;
      do {
        used[hp] = true;
        const Piece& p = pieces_[hp / 2];
        nodes.push_back(hp % 2 == 0 ? p.from : p.to);
        for (Side s : {0, 1}) {
          if (p.inside[s] != none) {
            face[s] = p.inside[s];
          } else if (p.along[s] != none) {
            const Halfedge_index g = (hp % 2 == 0) ? Halfedge_index(p.along[s]) : mesh(s).opposite(Halfedge_index(p.along[s]));
            if (mesh(s).is_border(g)) outside = true;
            else face[s] = mesh(s).face(g).idx();
          }
        }
        const std::uint32_t v = head(hp);
        const std::uint32_t twin = hp ^ 1u;
        const std::uint32_t k = position[twin];
        hp = around[k == begin[v] ? begin[v + 1] - 1 : k - 1];
      } while (hp != start);
      if (outside || face[0] == none || face[1] == none) continue;  // the outer face
      TessellationCell cell;
      cell.first_node = static_cast<std::uint32_t>(out_.cell_nodes.size());
      cell.node_count = static_cast<std::uint32_t>(nodes.size());
      cell.face_a = face[0];
      cell.face_b = face[1];
      out_.cell_nodes.insert(out_.cell_nodes.end(), nodes.begin(), nodes.end());
      out_.cells.push_back(cell);
    }
  }

  std::array<const Embedded<Point>*, 2> e_;
  MutualTessellation out_;
  std::vector<Piece> pieces_;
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
