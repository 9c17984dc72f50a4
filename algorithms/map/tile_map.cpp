#include "algorithms/map/tile_map.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>

#include "algorithms/map/map_builder.h"
#include "algorithms/map/map_from_overlay.h"
#include "algorithms/map/same_triangulation.h"
#include "algorithms/overlay/overlay.h"
#include "kernel/boundary_loops.h"
#include "kernel/error.h"
#include "kernel/predicates.h"
#include "kernel/stopwatch.h"
#include "kernel/topology.h"

namespace ism {
namespace {

using Q = Exact_rational;
constexpr double pi = 3.14159265358979323846;

// One point of a path where either mesh has a vertex: its arc-length fraction and its
// exact place on each ORIGINAL mesh. `vertex[s]` is the refined vertex of side s at
// this point, or -1 when side s has a point inside one of its path's edges here.
struct PathSample {
  double s = 0;
  std::array<long, 2> vertex{-1, -1};
  std::array<ExactSurfacePoint::InFace, 2> place;
};

// The exact place of the point at exact parameter t of the refined segment u -> v,
// expressed in an original face holding both ends (one exists: a refined edge lies in
// an original face).
ExactSurfacePoint::InFace place_on_segment(const ExactSurfacePoint::InFace& u, const ExactSurfacePoint::InFace& v,
                                           const Q& t, const Mesh& original, const std::vector<Triangle>& triangles) {
  std::vector<std::uint32_t> candidates{u.face.idx(), v.face.idx()};
  const Triangle& from = triangles.at(u.face.idx());
  for (int j = 0; j < 3; ++j) {
    if (CGAL::sign(u.weights[j]) == 0) continue;
    for (Face_index f : CGAL::faces_around_target(original.halfedge(Vertex_index(from[j])), original))
      if (f != Mesh::null_face()) candidates.push_back(static_cast<std::uint32_t>(f.idx()));
  }
  std::uint32_t face = static_cast<std::uint32_t>(-1);
  for (std::uint32_t f : candidates)
    if (lies_on_face(u, f, triangles) && lies_on_face(v, f, triangles)) {
      face = f;
      break;
    }
  if (face == static_cast<std::uint32_t>(-1))
    throw PreconditionError("map_tiles: a refined path edge leaves every original face");
  ExactSurfacePoint::InFace out{Face_index(face), {0, 0, 0}};
  add_scaled(out, u, Q(1) - t, triangles);
  add_scaled(out, v, t, triangles);
  return out;
}

// Merges the vertex chains of one path on A and on B by arc-length fraction; or, when
// `by_index` (a path of a patch whose two tiles are the same triangulation, which
// needs both chains of one length), pairs vertex i of A's chain with vertex i of B's
// at A's fraction.
std::vector<PathSample> match_path(const MeshPartition& partition, std::size_t path,
                                   const std::array<std::vector<ExactSurfacePoint::InFace>, 2>& refined_place,
                                   const std::array<const std::vector<Triangle>*, 2>& triangles,
                                   const std::array<const Mesh*, 2>& original, const PathFractions* given,
                                   bool by_index) {
  std::array<std::vector<double>, 2> s;
  std::array<const std::vector<std::uint32_t>*, 2> chain{};
  for (int side = 0; side < 2; ++side) {
    chain[side] = &partition.side[side].path_vertices.at(path);
    if (!given) {
      // Matched by index, B's vertices take A's fractions: B's own are never needed.
      if (by_index && side == 1) break;
      s[side] = arc_fractions(partition.side[side].refined, *chain[side]);
      continue;
    }
    s[side] = (*given)[static_cast<std::size_t>(side)].at(path);
    if (s[side].size() != chain[side]->size())
      throw PreconditionError("map_tiles: path " + std::to_string(path) + " of mesh " + (side == 0 ? "A" : "B") +
                              " has " + std::to_string(chain[side]->size()) + " vertices but " +
                              std::to_string(s[side].size()) + " fractions");
    check_fractions(s[side]);
  }
  std::vector<PathSample> out;
  if (by_index) {
    if (chain[0]->size() != chain[1]->size())
      throw PreconditionError("map_tiles: path " + std::to_string(path) + " matched by index has chains of two lengths");
    for (std::size_t i = 0; i < s[0].size(); ++i) {
      PathSample sample;
      sample.s = s[0][i];
      for (int side = 0; side < 2; ++side) {
        sample.vertex[side] = (*chain[side])[i];
        sample.place[side] = refined_place[side].at((*chain[side])[i]);
      }
      out.push_back(std::move(sample));
    }
    return out;
  }
  std::array<std::size_t, 2> next{0, 0};
  while (next[0] < s[0].size() || next[1] < s[1].size()) {
    PathSample sample;
    const bool take_a = next[0] < s[0].size() && (next[1] >= s[1].size() || s[0][next[0]] <= s[1][next[1]]);
    const bool take_b = next[1] < s[1].size() && (next[0] >= s[0].size() || s[1][next[1]] <= s[0][next[0]]);
    sample.s = take_a ? s[0][next[0]] : s[1][next[1]];
    for (int side = 0; side < 2; ++side) {
      const bool here = side == 0 ? take_a : take_b;
      if (here) {
        sample.vertex[side] = (*chain[side])[next[side]];
        sample.place[side] = refined_place[side].at((*chain[side])[next[side]]);
      } else {
        // Strictly inside segment (next - 1, next) of this side, at the exact fraction.
        const std::size_t j = next[side] - 1;
        const Q t = (Q(sample.s) - Q(s[side][j])) / (Q(s[side][j + 1]) - Q(s[side][j]));
        sample.place[side] = place_on_segment(refined_place[side].at((*chain[side])[j]),
                                              refined_place[side].at((*chain[side])[j + 1]), t, *original[side],
                                              *triangles[side]);
      }
    }
    if (take_a) ++next[0];
    if (take_b) ++next[1];
    out.push_back(std::move(sample));
  }
  return out;
}

// Every face strictly counterclockwise (exact orientation).
bool all_counterclockwise(const Mesh& mesh, const std::vector<Point_2>& uv) {
  for (Face_index f : mesh.faces()) {
    const auto c = face_corners(f, mesh);
    if (orientation_2(uv[c[0].idx()], uv[c[1].idx()], uv[c[2].idx()]) != Orientation::positive) return false;
  }
  return true;
}

// Union-find over face corners.
struct CornerSets {
  std::vector<std::uint32_t> parent;
  explicit CornerSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void join(std::uint32_t x, std::uint32_t y) { parent[find(x)] = find(y); }
};

// Exactly: consecutive points turn strictly left about the origin, and every three
// consecutive points turn strictly left, i.e. the chain is strictly convex in order.
bool strictly_convex_chain(const std::vector<Point_2>& p) {
  const Point_2 origin(0, 0);
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    if (orientation_2(origin, p[i], p[i + 1]) != Orientation::positive) return false;
    if (i > 0 && orientation_2(p[i - 1], p[i], p[i + 1]) != Orientation::positive) return false;
  }
  return true;
}

// The disk positions of one side's samples (both meshes' path vertices, merged by arc
// length), side k of n spanning angles [2 pi k / n, 2 pi (k + 1) / n] of the unit
// circle. Kanai places them by arc-length fraction. When two fractions are within
// rounding of each other (a mesh mapped to a copy of itself puts A's and B's samples
// there) the rounded circle points can coincide or turn right, and no weights embed the
// tile; then each fraction is blended with its sample's rank, which spreads the points
// apart. Both tiles of the patch walk the same samples, so they get the same positions;
// corners stay at fraction 0 and 1. \throw PreconditionError naming the patch and the
// path when even the spread points are not strictly convex in order.
std::vector<Point_2> side_positions(const std::vector<PathSample>& along, bool reversed, std::size_t k, std::size_t n,
                                    std::size_t patch, std::size_t path) {
  const auto layout = [&](double rank_weight) {
    std::vector<Point_2> positions;
    const double last = static_cast<double>(along.size() - 1);
    for (std::size_t q = 0; q < along.size(); ++q) {
      const double fraction = reversed ? 1.0 - along[q].s : along[q].s;
      const double rank = q + 1 == along.size() ? 1.0 : static_cast<double>(q) / last;
      positions.push_back(tile_boundary_point(k, (1 - rank_weight) * fraction + rank_weight * rank, n));
    }
    return positions;
  };
  std::vector<Point_2> by_arc_length = layout(0);
  if (strictly_convex_chain(by_arc_length)) return by_arc_length;
  std::vector<Point_2> spread = layout(0.05);
  if (!strictly_convex_chain(spread))
    throw PreconditionError("map_tiles: patch " + std::to_string(patch) + ": the " + std::to_string(along.size()) +
                            " disk positions along path " + std::to_string(path) +
                            " do not turn strictly left in order (exact orientation)");
  return spread;
}

// Side k of a patch on mesh `side`, from its corner k to corner k + 1.
std::vector<std::uint32_t> side_chain(const MeshPartition& partition, int side, const PatchSide& ps) {
  std::vector<std::uint32_t> chain = partition.side[side].path_vertices.at(ps.path);
  if (ps.reversed) std::reverse(chain.begin(), chain.end());
  return chain;
}

// One side (A or B) of one patch, cut out as its own mesh with both meshes' boundary
// points and its fixed disk positions.
struct TileSide {
  Mesh mesh;
  Refinement refine;             // tile vertex -> exact place on the original mesh
  std::vector<Point_2> fixed;    // per tile vertex; boundary entries are set
  std::vector<long> refined_vertex;  // per tile vertex: its refined vertex, -1 for inserted ones
};

TileSide cut_tile(const MeshPartition& partition, int side, std::size_t patch_id,
                  const std::vector<std::vector<PathSample>>& samples,
                  const std::vector<ExactSurfacePoint::InFace>& refined_place,
                  const std::vector<Triangle>& original_triangles, const std::vector<char>& is_network_edge) {
  const PartitionSide& part = partition.side[side];
  const Mesh& refined = part.refined;
  const PartitionPatch& patch = partition.patches.at(patch_id);
  std::vector<Face_index> faces;
  for (Face_index f : refined.faces())
    if (part.face_patch.at(f.idx()) == static_cast<int>(patch_id)) faces.push_back(f);
  if (faces.empty()) throw PreconditionError("map_tiles: patch " + std::to_string(patch_id) + " has no faces");

  // Corners of the patch's faces, joined across edges that are not cut (not network,
  // not border): each class is one tile vertex (a feature touched twice gives two).
  std::vector<std::int64_t> local(refined.number_of_faces(), -1);
  for (std::size_t i = 0; i < faces.size(); ++i) local[faces[i].idx()] = static_cast<std::int64_t>(i);
  CornerSets sets(3 * faces.size());
  const auto corner_of = [&](std::size_t face, Vertex_index v) -> std::uint32_t {
    const auto c = face_corners(faces[face], refined);
    for (int k = 0; k < 3; ++k)
      if (c[k] == v) return static_cast<std::uint32_t>(3 * face + k);
    throw PreconditionError("map_tiles: corner lookup failed");
  };
  for (std::size_t i = 0; i < faces.size(); ++i) {
    for (Halfedge_index h : CGAL::halfedges_around_face(refined.halfedge(faces[i]), refined)) {
      const Halfedge_index o = refined.opposite(h);
      if (refined.is_border(o) || is_network_edge[refined.edge(h).idx()]) continue;
      const std::int64_t j = local[refined.face(o).idx()];
      if (j < 0) continue;
      sets.join(corner_of(i, refined.source(h)), corner_of(static_cast<std::size_t>(j), refined.source(h)));
      sets.join(corner_of(i, refined.target(h)), corner_of(static_cast<std::size_t>(j), refined.target(h)));
    }
  }
  std::vector<std::int64_t> tile_vertex_of_class(3 * faces.size(), -1);
  std::vector<std::uint32_t> refined_of_tile;  // tile vertex -> refined vertex
  TriangleSoup soup;
  std::vector<std::uint32_t> soup_face_original;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const auto c = face_corners(faces[i], refined);
    Triangle t{};
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t root = sets.find(static_cast<std::uint32_t>(3 * i + k));
      if (tile_vertex_of_class[root] < 0) {
        tile_vertex_of_class[root] = static_cast<std::int64_t>(refined_of_tile.size());
        refined_of_tile.push_back(c[k].idx());
        soup.points.push_back(refined.point(c[k]));
      }
      t[k] = static_cast<Index>(tile_vertex_of_class[root]);
    }
    soup.triangles.push_back(t);
    soup_face_original.push_back(part.face_original.at(faces[i].idx()));
  }
  Mesh cut = build_mesh(soup);
  const auto loops = boundary_loops(cut);
  if (loops.size() != 1 || euler_characteristic(cut) != 1)
    throw PreconditionError("map_tiles: patch " + std::to_string(patch_id) + " is not a disk on mesh " +
                            (side == 0 ? "A" : "B"));
  const std::vector<Vertex_index>& loop = loops[0];

  // Align the loop with the patch's sides: side 0 starts at its corner and continues
  // along its path.
  const std::vector<std::uint32_t> first = side_chain(partition, side, patch.sides.at(0));
  std::size_t start = loop.size();
  for (std::size_t i = 0; i < loop.size() && start == loop.size(); ++i)
    if (refined_of_tile[loop[i].idx()] == first[0] && refined_of_tile[loop[(i + 1) % loop.size()].idx()] == first[1])
      start = i;
  if (start == loop.size())
    throw PreconditionError("map_tiles: patch " + std::to_string(patch_id) + "'s boundary does not follow its sides");

  // Walk the sides: every loop vertex gets its sample; between consecutive loop
  // vertices, the other mesh's samples are inserted as new tile vertices.
  const std::size_t n = patch.sides.size();
  std::vector<Point_2> fixed(refined_of_tile.size(), Point_2(0, 0));
  std::vector<ExactSurfacePoint::InFace> tile_place(refined_of_tile.size());
  for (std::size_t v = 0; v < refined_of_tile.size(); ++v) tile_place[v] = refined_place.at(refined_of_tile[v]);
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> inserted;  // directed loop edge -> new vertices
  std::size_t at = start;
  for (std::size_t k = 0; k < n; ++k) {
    const PatchSide& ps = patch.sides[k];
    std::vector<PathSample> along = samples.at(ps.path);
    if (ps.reversed) std::reverse(along.begin(), along.end());
    std::uint32_t previous = loop[at % loop.size()].idx();
    std::vector<std::uint32_t> pending;
    const std::vector<Point_2> positions = side_positions(along, ps.reversed, k, n, patch_id, ps.path);
    for (std::size_t q = 0; q < along.size(); ++q) {
      const PathSample& sample = along[q];
      const Point_2& position = positions[q];
      if (q + 1 == along.size()) break;  // the next side's first sample (its corner)
      if (sample.vertex[side] >= 0) {
        const std::uint32_t v = loop[at % loop.size()].idx();
        if (refined_of_tile[v] != static_cast<std::uint32_t>(sample.vertex[side]))
          throw PreconditionError("map_tiles: patch " + std::to_string(patch_id) + "'s boundary leaves its path");
        if (q > 0) {
          inserted[{previous, v}] = pending;
          pending.clear();
        }
        fixed[v] = position;
        previous = v;
        ++at;
      } else {
        const std::uint32_t v = static_cast<std::uint32_t>(soup.points.size());
        soup.points.push_back(Point_3(0, 0, 0));  // set from its exact place below
        fixed.push_back(position);
        tile_place.push_back(sample.place[side]);
        pending.push_back(v);
      }
    }
    // Close the side at the next corner.
    const std::uint32_t corner = loop[at % loop.size()].idx();
    inserted[{previous, corner}] = pending;
    const PathSample& last = along.back();
    if (last.vertex[side] < 0 || refined_of_tile[corner] != static_cast<std::uint32_t>(last.vertex[side]))
      throw PreconditionError("map_tiles: patch " + std::to_string(patch_id) + "'s corners do not match its sides");
  }
  if (at != start + loop.size())
    throw PreconditionError("map_tiles: patch " + std::to_string(patch_id) + "'s sides do not cover its boundary");

  // Rebuild the tile's triangles with the inserted boundary points: a face with points
  // on one side becomes a fan from its opposite corner, a face with points on several
  // sides a fan around a new vertex at its centroid.
  TriangleSoup refined_soup;
  refined_soup.points = soup.points;
  Refinement refine;
  refine.vertex_place = tile_place;
  for (std::size_t i = 0; i < soup.triangles.size(); ++i) {
    const Triangle& t = soup.triangles[i];
    std::array<const std::vector<std::uint32_t>*, 3> on_side{};
    int sides_with_points = 0, the_side = -1;
    for (int k = 0; k < 3; ++k) {
      const auto found = inserted.find({t[k], t[(k + 1) % 3]});
      if (found != inserted.end() && !found->second.empty()) {
        on_side[k] = &found->second;
        ++sides_with_points;
        the_side = k;
      }
    }
    const std::uint32_t original = soup_face_original[i];
    if (sides_with_points == 0) {
      refined_soup.triangles.push_back(t);
      refine.face_original.push_back(original);
      continue;
    }
    std::vector<std::uint32_t> polygon;
    for (int k = 0; k < 3; ++k) {
      polygon.push_back(t[k]);
      if (on_side[k]) polygon.insert(polygon.end(), on_side[k]->begin(), on_side[k]->end());
    }
    if (sides_with_points == 1) {
      const std::uint32_t apex = t[(the_side + 2) % 3];
      const std::size_t a = static_cast<std::size_t>(std::find(polygon.begin(), polygon.end(), apex) - polygon.begin());
      for (std::size_t j = 1; j + 1 < polygon.size(); ++j)
        refined_soup.triangles.push_back({apex, polygon[(a + j) % polygon.size()], polygon[(a + j + 1) % polygon.size()]});
      for (std::size_t j = 1; j + 1 < polygon.size(); ++j) refine.face_original.push_back(original);
      continue;
    }
    const std::uint32_t centre = static_cast<std::uint32_t>(refined_soup.points.size());
    refined_soup.points.push_back(Point_3(0, 0, 0));
    fixed.push_back(Point_2(0, 0));
    ExactSurfacePoint::InFace middle{Face_index(original), {0, 0, 0}};
    for (int k = 0; k < 3; ++k) add_scaled(middle, tile_place[t[k]], Q(1) / Q(3), original_triangles);
    refine.vertex_place.push_back(middle);
    for (std::size_t j = 0; j < polygon.size(); ++j) {
      refined_soup.triangles.push_back({centre, polygon[j], polygon[(j + 1) % polygon.size()]});
      refine.face_original.push_back(original);
    }
  }
  TileSide tile;
  tile.mesh = build_mesh(refined_soup);
  tile.refine = std::move(refine);
  tile.refined_vertex.assign(tile.mesh.number_of_vertices(), -1);
  for (std::size_t v = 0; v < refined_of_tile.size(); ++v) tile.refined_vertex[v] = refined_of_tile[v];
  tile.fixed = std::move(fixed);
  return tile;
}

// Per refined edge of one side: whether a path runs along it.
std::vector<char> network_edges(const PartitionSide& part) {
  std::vector<char> on_path(part.refined.number_of_edges(), 0);
  for (const std::vector<std::uint32_t>& chain : part.path_vertices) {
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
      const auto h = part.refined.halfedge(Vertex_index(chain[k]), Vertex_index(chain[k + 1]));
      if (h == Mesh::null_halfedge()) throw PreconditionError("map_tiles: a path step is not a refined edge");
      on_path[part.refined.edge(h).idx()] = 1;
    }
  }
  return on_path;
}

// same_triangulation_patches (tile_map.h) with each side's network edges given.
std::vector<char> same_triangulation_patches(const MeshPartition& partition,
                                             const std::array<std::vector<char>, 2>& is_network_edge) {
  std::array<std::vector<std::size_t>, 2> faces_of_patch;
  for (int side = 0; side < 2; ++side) {
    faces_of_patch[side].assign(partition.patches.size(), 0);
    for (const int q : partition.side[side].face_patch)
      if (q >= 0 && static_cast<std::size_t>(q) < partition.patches.size()) ++faces_of_patch[side][q];
  }
  std::vector<char> same(partition.patches.size(), 0);
  for (std::size_t patch = 0; patch < partition.patches.size(); ++patch) {
    const PartitionPatch& pp = partition.patches[patch];
    bool lengths_agree = faces_of_patch[0][patch] == faces_of_patch[1][patch] && !pp.sides.empty();
    for (const PatchSide& ps : pp.sides)
      lengths_agree = lengths_agree && partition.side[0].path_vertices.at(ps.path).size() ==
                                           partition.side[1].path_vertices.at(ps.path).size();
    if (!lengths_agree) continue;
    std::array<Halfedge_index, 2> seed;
    std::array<RegionContinues, 2> continues;
    bool seeded = true;
    for (int side = 0; side < 2; ++side) {
      const Mesh& refined = partition.side[side].refined;
      const std::vector<int>& face_patch = partition.side[side].face_patch;
      const std::vector<std::uint32_t> chain = side_chain(partition, side, pp.sides[0]);
      seed[side] = refined.halfedge(Vertex_index(chain[0]), Vertex_index(chain[1]));
      seeded = seeded && seed[side] != Mesh::null_halfedge() && !refined.is_border(seed[side]) &&
               face_patch.at(refined.face(seed[side]).idx()) == static_cast<int>(patch);
      const std::vector<char>& network = is_network_edge[side];
      continues[side] = [&refined, &face_patch, &network, patch](Halfedge_index h) {
        const Halfedge_index o = refined.opposite(h);
        return !refined.is_border(o) && !network[refined.edge(h).idx()] &&
               face_patch[refined.face(o).idx()] == static_cast<int>(patch);
      };
    }
    if (!seeded) continue;
    const std::optional<RegionMatch> match = match_regions(partition.side[0].refined, seed[0], continues[0],
                                                           partition.side[1].refined, seed[1], continues[1]);
    if (!match || match->faces != faces_of_patch[0][patch]) continue;
    bool sides_agree = true;
    for (const PatchSide& ps : pp.sides) {
      const std::vector<std::uint32_t>& a = partition.side[0].path_vertices[ps.path];
      const std::vector<std::uint32_t>& b = partition.side[1].path_vertices[ps.path];
      for (std::size_t i = 0; i < a.size() && sides_agree; ++i) sides_agree = match->vertex_b[a[i]] == static_cast<long>(b[i]);
    }
    same[patch] = sides_agree;
  }
  return same;
}

// B's tile drawn with A's embedding: per vertex of tile B, A's position of its vertex
// (match_regions over the two cut tiles, from the first edge of side 0). Empty when the
// cut tiles do not match, which same_triangulation_patches makes unexpected.
std::vector<Point_2> drawn_as_a(const MeshPartition& partition, const PartitionPatch& patch,
                                const std::array<TileSide, 2>& tile, const std::vector<Point_2>& uv_a) {
  std::array<Halfedge_index, 2> seed{Mesh::null_halfedge(), Mesh::null_halfedge()};
  for (int side = 0; side < 2; ++side) {
    const std::vector<std::uint32_t> chain = side_chain(partition, side, patch.sides.at(0));
    const Mesh& mesh = tile[side].mesh;
    // The halfedge from chain[0] to chain[1] is unique (a path may bound a patch twice,
    // once each way, kernel/mesh_partition.h, but then the other way is the reverse
    // halfedge), so one halfedge of the tile runs along the first edge of side 0 with
    // the tile on its left.
    for (Halfedge_index h : mesh.halfedges())
      if (!mesh.is_border(h) && tile[side].refined_vertex[mesh.source(h).idx()] == static_cast<long>(chain[0]) &&
          tile[side].refined_vertex[mesh.target(h).idx()] == static_cast<long>(chain[1]) && mesh.is_border(mesh.opposite(h))) {
        seed[side] = h;
        break;
      }
    if (seed[side] == Mesh::null_halfedge()) return {};
  }
  const RegionContinues inner_a = [&](Halfedge_index h) { return !tile[0].mesh.is_border(tile[0].mesh.opposite(h)); };
  const RegionContinues inner_b = [&](Halfedge_index h) { return !tile[1].mesh.is_border(tile[1].mesh.opposite(h)); };
  const std::optional<RegionMatch> match = match_regions(tile[0].mesh, seed[0], inner_a, tile[1].mesh, seed[1], inner_b);
  if (!match || match->faces != tile[0].mesh.number_of_faces() || match->faces != tile[1].mesh.number_of_faces() ||
      tile[0].mesh.number_of_vertices() != tile[1].mesh.number_of_vertices())
    return {};
  std::vector<Point_2> uv_b(tile[1].mesh.number_of_vertices());
  for (std::size_t v = 0; v < match->vertex_b.size(); ++v) {
    if (match->vertex_b[v] < 0) return {};
    uv_b[static_cast<std::size_t>(match->vertex_b[v])] = uv_a[v];
  }
  return uv_b;
}

}  // namespace

std::vector<double> arc_fractions(const Mesh& mesh, const std::vector<std::uint32_t>& chain) {
  std::vector<double> s(chain.size(), 0.0);
  for (std::size_t k = 1; k < chain.size(); ++k)
    s[k] = s[k - 1] + std::sqrt(CGAL::to_double(
                          CGAL::squared_distance(mesh.point(Vertex_index(chain[k - 1])), mesh.point(Vertex_index(chain[k])))));
  const double total = s.back();
  if (!(total > 0)) throw PreconditionError("map_tiles: a path has zero length");
  for (double& x : s) x /= total;
  s.back() = 1.0;
  check_fractions(s);
  return s;
}

void check_fractions(const std::vector<double>& s) {
  if (s.size() < 2 || s.front() != 0.0 || s.back() != 1.0)
    throw PreconditionError("map_tiles: a path's fractions must run from exactly 0 to exactly 1");
  // Matching the two meshes' samples needs distinct fractions along each path, and a
  // tile that draws the path reversed uses 1 - s (rounded): distinct too.
  for (std::size_t k = 1; k < s.size(); ++k)
    if (!(s[k] > s[k - 1]) || !(1.0 - s[k] < 1.0 - s[k - 1]))
      throw PreconditionError("map_tiles: a path has a step too short for its fractions (or they do not increase)");
}

Point_2 tile_boundary_point(std::size_t k, double fraction, std::size_t n) {
  const double angle = 2 * pi * (static_cast<double>(k) + fraction) / static_cast<double>(n);
  return {std::cos(angle), std::sin(angle)};
}

std::vector<char> same_triangulation_patches(const MeshPartition& partition) {
  return same_triangulation_patches(partition, {network_edges(partition.side[0]), network_edges(partition.side[1])});
}

TileMapResult map_tiles(const MeshPartition& partition, const Mesh& original_a, const Mesh& original_b,
                        std::string options_json, const TileMapOptions& options) {
  if (!partition.legal())
    throw PreconditionError("map_tiles: the partition is not certified legal (it is " + to_string(partition.verdict) + ")");
  const std::array<const Mesh*, 2> original{&original_a, &original_b};
  MapBuilder builder(mesh_points(original_a), mesh_triangles(original_a), mesh_points(original_b),
                     mesh_triangles(original_b));
  const std::array<const std::vector<Triangle>*, 2> triangles{&builder.triangles_a(), &builder.triangles_b()};

  // Exact places of every refined vertex, and which refined edges carry paths.
  std::array<std::vector<ExactSurfacePoint::InFace>, 2> refined_place;
  std::array<std::vector<char>, 2> is_network_edge;
  for (int side = 0; side < 2; ++side) {
    const PartitionSide& part = partition.side[side];
    for (const SurfacePoint& p : part.vertex_on_original) refined_place[side].push_back(exact_place(p, *original[side]));
    is_network_edge[side] = network_edges(part);
  }
  // Patches whose two tiles are the same triangulation (a mesh and a copy of it): their
  // paths are matched vertex for vertex and B's tile is drawn with A's embedding, so
  // the overlay is the identity of the tile and no cell is thinner than a face. Not
  // for given embeddings or fractions (ISM's charts), which decide the map themselves.
  std::vector<char> same(partition.patches.size(), 0);
  if (!options.embed && !options.path_fractions) same = same_triangulation_patches(partition, is_network_edge);
  std::vector<char> by_index(partition.paths.size(), 0);
  for (std::size_t patch = 0; patch < partition.patches.size(); ++patch)
    if (same[patch])
      for (const PatchSide& ps : partition.patches[patch].sides) by_index[ps.path] = 1;
  std::vector<std::vector<PathSample>> samples;
  for (std::size_t p = 0; p < partition.paths.size(); ++p)
    samples.push_back(match_path(partition, p, refined_place, triangles, original, options.path_fractions, by_index[p]));

  TileMapResult result;
  std::size_t cells = 0;
  for (std::size_t patch = 0; patch < partition.patches.size(); ++patch) {
    std::array<TileSide, 2> tile;
    std::array<std::vector<Point_2>, 2> uv;
    for (int side = 0; side < 2; ++side) {
      tile[side] = cut_tile(partition, side, patch, samples, refined_place[side], *triangles[side], is_network_edge[side]);
      // The tile's 3D geometry feeds the disk map's weights: every vertex at the
      // position of its exact place on the original mesh, rounded.
      for (Vertex_index v : tile[side].mesh.vertices()) {
        const ExactSurfacePoint::InFace& place = tile[side].refine.vertex_place[v.idx()];
        const Triangle& corners = triangles[side]->at(place.face.idx());
        Q x = 0, y = 0, z = 0;
        for (int k = 0; k < 3; ++k) {
          const Point_3& c = original[side]->point(Vertex_index(corners[k]));
          x += place.weights[k] * Q(c.x());
          y += place.weights[k] * Q(c.y());
          z += place.weights[k] * Q(c.z());
        }
        tile[side].mesh.point(v) = Point_3(round_to_double(x), round_to_double(y), round_to_double(z));
      }
      const auto certified = [&](const std::vector<Point_2>& embedding, std::string* why) {
        if (!options.certify_embedding) return true;
        *why = options.certify_embedding(tile[side].mesh, embedding);
        if (!why->empty()) return false;
        ++result.embeddings_certified;
        return true;
      };
      std::string failure;
      if (side == 1 && same[patch]) {
        std::vector<Point_2> as_a = drawn_as_a(partition, partition.patches[patch], tile, uv[0]);
        if (!as_a.empty() && all_counterclockwise(tile[1].mesh, as_a) && certified(as_a, &failure)) {
          uv[1] = std::move(as_a);
          ++result.same_triangulation_tiles;
          continue;
        }
      }
      if (options.embed) {
        const TileEmbeddingInput input{patch, side, &tile[side].mesh, tile[side].refined_vertex, &tile[side].fixed};
        std::vector<Point_2> custom = options.embed(input);
        if (custom.size() == tile[side].mesh.number_of_vertices() && all_counterclockwise(tile[side].mesh, custom) &&
            certified(custom, &failure)) {
          uv[side] = std::move(custom);
          continue;
        }
        ++result.custom_fallbacks;
      }
      DiskMapOptions disk;
      disk.method = options.method;
      disk.boundary.shape = BoundaryShape::fixed;
      disk.boundary.positions = tile[side].fixed;
      DiskMap map = map_to_disk(tile[side].mesh, disk);
      for (const std::string& f : map.fallbacks)
        result.fallbacks.push_back("patch " + std::to_string(patch) + (side == 0 ? " A: " : " B: ") + f);
      if (!map.locally_injective)
        throw PreconditionError("map_tiles: the embedding of patch " + std::to_string(patch) + " on mesh " +
                                (side == 0 ? "A" : "B") + " is not locally injective");
      if (!certified(map.uv, &failure))
        throw PreconditionError("map_tiles: the embedding of patch " + std::to_string(patch) + " on mesh " +
                                (side == 0 ? "A" : "B") + " does not certify: " + failure);
      uv[side] = std::move(map.uv);
    }
    const MutualTessellation m = overlay_planar({tile[0].mesh, uv[0]}, {tile[1].mesh, uv[1]});
    result.crossings += m.crossings;
    cells += m.cells.size();
    if (cells > options.max_cells)
      throw PreconditionError("map_tiles: the tile overlays exceed " + std::to_string(options.max_cells) +
                              " cells at patch " + std::to_string(patch) + " of " +
                              std::to_string(partition.patches.size()) + " (" + std::to_string(m.cells.size()) +
                              " cells from " + std::to_string(tile[0].mesh.number_of_faces()) + " + " +
                              std::to_string(tile[1].mesh.number_of_faces()) +
                              " faces: the tiles are shaped very differently; give more features)");
    if (options.progress)
      options.progress("tile " + std::to_string(patch + 1) + "/" + std::to_string(partition.patches.size()) + ": " + std::to_string(tile[0].mesh.number_of_faces()) + " + " +
                       std::to_string(tile[1].mesh.number_of_faces()) + " faces, " + std::to_string(m.cells.size()) +
                       " cells, " + std::to_string(m.crossings) + " crossings");
    const Stopwatch building;
    add_overlay(builder, m, OverlayDomain::planar, tile[0].mesh, tile[0].refine, tile[1].mesh, tile[1].refine,
                static_cast<std::uint32_t>(patch), options.filtered_places);
    result.build_seconds += building.seconds();
    ++result.tiles;
  }

  // The partition in map terms: features and path samples are nodes (added again,
  // they are found, being equal places).
  MapPartition map_partition;
  for (std::size_t f = 0; f < partition.features; ++f) {
    const ExactSurfacePoint::InFace a = refined_place[0].at(partition.side[0].feature_vertex.at(f));
    const ExactSurfacePoint::InFace b = refined_place[1].at(partition.side[1].feature_vertex.at(f));
    map_partition.feature_nodes.push_back(builder.add_node(a, b));
  }
  for (std::size_t p = 0; p < partition.paths.size(); ++p) {
    MapPartition::Path path;
    path.from = partition.paths[p].from;
    path.to = partition.paths[p].to;
    for (const PathSample& sample : samples[p]) path.nodes.push_back(builder.add_node(sample.place[0], sample.place[1]));
    map_partition.paths.push_back(std::move(path));
  }
  const Stopwatch finishing;
  result.map = builder.finish(std::move(options_json));
  result.build_seconds += finishing.seconds();
  result.centroid_splits = builder.centroid_splits();
  result.nodes_filtered = builder.nodes_filtered();
  result.nodes_exact = builder.nodes_exact();
  map_partition.cell_patch = builder.cell_tags();
  map_partition.patches = partition.patches.size();
  result.map.partition = std::move(map_partition);
  result.map.has_partition = true;
  return result;
}

}  // namespace ism
