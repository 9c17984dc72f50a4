// Tracing a segment through a planar triangulation (Alexa 2002, section 4.4.1: walk
// each edge of one mesh through the faces of the other). The walk visits only the
// faces, edges and vertices the segment meets, so its cost is proportional to what
// it crosses. Every decision is an exact predicate on the input doubles: orientation
// signs decide sides and crossings; the segment parameters of the points it meets
// are exact rationals, so their order along the segment is exact too.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "kernel/kernels.h"
#include "kernel/mesh.h"
#include "kernel/mesh_element.h"

namespace ism {

// A point where the segment meets the triangulation's edges, strictly between its
// endpoints: a vertex, or a crossing of an edge's interior. A crossed halfedge is
// oriented from the segment's right side to its left side. Stations come in order
// along the segment; their exact parameters are constructed by whoever needs them.
using TraceStation = MeshElement;  // vertex, or edge (the crossed halfedge)

// The open part of the segment between two consecutive stations (or endpoints):
// inside a face, or along an edge (the halfedge pointing the segment's way).
using TracePiece = MeshElement;  // face, or edge

// Flat buffers that traces append to (one allocation for all the edges of a mesh).
struct TraceBuffers {
  std::vector<TraceStation> stations;
  std::vector<TracePiece> pieces;
};

// Traces p -> q through the triangulation (mesh, uv) starting from the place of p,
// appends its stations (in order along the segment) and its pieces (one more than
// the stations) to `out`, and returns the place of q. When q's place is known and is
// a face (`end`), the walk stops on entering that face instead of testing q against
// every edge it leaves by: the same stations and pieces, with fewer predicates.
// \pre the embedding is valid (every face strictly counterclockwise), p lies in
//      `start`, p != q; \throw PreconditionError when the segment leaves the domain.
MeshElement trace_segment(const Mesh& mesh, const std::vector<Point_2>& uv, const Point_2& p, const Point_2& q,
                          const MeshElement& start, TraceBuffers& out, std::optional<MeshElement> end = std::nullopt);

// The place of p found by visiting every element (for seeding walks). \throw
// PreconditionError when p is outside the triangulation.
MeshElement locate_by_scan(const Mesh& mesh, const std::vector<Point_2>& uv, const Point_2& p);

// The same place, found by tracing from the first vertex to p, which meets a few
// hundred faces instead of every element (by the scan where the domain is not convex
// and the segment leaves it). An edge is named by its edge's first halfedge, as the
// scan names it. \pre p is not at an isolated vertex (the scan finds such a vertex,
// the walk the face around it).
MeshElement locate_by_walk(const Mesh& mesh, const std::vector<Point_2>& uv, const Point_2& p);

// The same walk on the sphere: the minor great arc p -> q through a triangulation of
// the sphere given by its vertices' rays xyz (faces counterclockwise seen from
// outside, every face with det > 0). Points are rays: scaling one changes nothing.
// \pre p and q are not on one ray.
MeshElement trace_arc(const Mesh& mesh, const std::vector<Point_3>& xyz, const Point_3& p, const Point_3& q,
                      const MeshElement& start, TraceBuffers& out, std::optional<MeshElement> end = std::nullopt);
MeshElement locate_on_sphere_by_scan(const Mesh& mesh, const std::vector<Point_3>& xyz, const Point_3& p);

}  // namespace ism
