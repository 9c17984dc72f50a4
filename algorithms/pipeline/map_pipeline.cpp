#include "algorithms/pipeline/map_pipeline.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <nlohmann/json.hpp>

#include "algorithms/ism/constrained_simplification.h"
#include "algorithms/map/map_from_overlay.h"
#include "algorithms/map/stretch.h"
#include "algorithms/map/tile_map.h"
#include "algorithms/overlay/overlay.h"
#include "algorithms/partition/stretch_lower_bound.h"
#include "algorithms/pipeline/path_order_choice.h"
#include "kernel/run_both.h"
#include "kernel/topology.h"
#include "validation/chart_certificate.h"
#include "validation/embedding_certificate.h"
#include "validation/partition_certificate.h"

namespace ism {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

void report(const MapPipelineOptions& options, const std::string& line) {
  if (options.progress) options.progress(line);
}

using Stage = MapPipelineError::Stage;

// The vertices of both refined meshes of a legal partition (0 otherwise).
std::size_t refined_vertices(const MeshPartition& p) {
  return p.legal() ? p.side[0].refined.number_of_vertices() + p.side[1].refined.number_of_vertices() : 0;
}

MeshPartition partition_stage(const Mesh& a, const Mesh& b, const FeaturePairs& pairs, const MapPipelineOptions& options,
                              MapPipelineResult& out) {
  const auto stage = Clock::now();
  report(options, "partitioning from " + std::to_string(pairs.size()) + " features");
  CertifiedPartitionOptions partition_options;
  partition_options.validate = options.validate;
  partition_options.progress = options.progress;
  // ISM simplifies both meshes to the network as a triangle mesh, which must then be
  // simplicial; Kanai's tiles need no such thing.
  partition_options.simplicial_network = options.method == MapMethod::ism;
  const auto traced = [&](PathOrder order, CertifiedPartitionOptions o) {
    o.order_by_longer_length = order == PathOrder::longer;
    try {
      return certified_partition(a, b, pairs, o);
    } catch (const PreconditionError& e) {
      throw MapPipelineError(Stage::partition, 1, e.what());
    }
  };
  MeshPartition partition;
  if (options.path_order == PathOrder::automatic && options.method == MapMethod::ism) {
    // Both orders are traced and one is kept (path_order_choice.h).
    //
    // Inserted features sit at face centres with no correspondence to guide them, and
    // each costs a fresh round of candidates: the second order may insert at most two
    // more than the first (on pyramid / Eiffel it kept inserting where A's order
    // needed none); beyond that it counts as failed. The two orders are traced at once
    // (with --threads 2 or more), the second's cap lowered as soon as the first ends;
    // an insertion the cap would have refused and that happened before is caught
    // afterwards, so the kept partition is the one tracing them in turn gives. The
    // second's progress lines follow the first's.
    std::atomic<std::size_t> second_cap{partition_options.max_inserted_features};
    CertifiedPartitionOptions second_options = partition_options;
    std::vector<std::string> second_lines;
    second_options.inserted_limit = &second_cap;
    second_options.progress = [&](const std::string& line) { second_lines.push_back(line); };
    MeshPartition other;
    run_both_if(
        options.threads > 1,
        [&] {
          try {
            partition = traced(PathOrder::a_length, partition_options);
          } catch (...) {
            second_cap = 0;  // the first's failure stands: stop the second soon
            throw;
          }
          if (partition.legal()) second_cap = partition.inserted_features + 2;
        },
        [&] {
          try {
            other = traced(PathOrder::longer, second_options);
          } catch (const std::exception&) {  // the second order is optional: A's stands
            other.verdict = MeshPartition::Verdict::illegal;
          }
        });
    if (options.progress)
      for (const std::string& line : second_lines) options.progress(line);
    if (partition.legal()) out.stretch_bound_a_length = partition_stretch_lower_bound(partition);
    if (partition.legal() && other.legal() && other.inserted_features > partition.inserted_features + 2)
      other.verdict = MeshPartition::Verdict::illegal;
    if (other.legal()) out.stretch_bound_longer = partition_stretch_lower_bound(other);
    out.refined_vertices_a_length = refined_vertices(partition);
    out.refined_vertices_longer = refined_vertices(other);
    const PathOrder kept = choose_path_order({partition.legal(), out.stretch_bound_a_length, out.refined_vertices_a_length},
                                             {other.legal(), out.stretch_bound_longer, out.refined_vertices_longer});
    if (kept == PathOrder::longer) {
      partition = std::move(other);
      out.path_order = PathOrder::longer;
    }
    report(options, "partition: stretch bound " + std::to_string(out.stretch_bound_a_length) + " by A's lengths, " +
                        std::to_string(out.stretch_bound_longer) + " by the longer; refined vertices " +
                        std::to_string(out.refined_vertices_a_length) + " and " + std::to_string(out.refined_vertices_longer) +
                        "; kept " + to_string(out.path_order));
  } else {
    out.path_order = options.path_order == PathOrder::longer ? PathOrder::longer : PathOrder::a_length;
    partition = traced(out.path_order, partition_options);
    if (partition.legal()) {
      const double bound = partition_stretch_lower_bound(partition);
      (out.path_order == PathOrder::longer ? out.stretch_bound_longer : out.stretch_bound_a_length) = bound;
      (out.path_order == PathOrder::longer ? out.refined_vertices_longer : out.refined_vertices_a_length) =
          refined_vertices(partition);
    }
  }
  if (!partition.legal()) throw MapPipelineError(Stage::partition_legality, 1, partition.failure);
  out.features = pairs.size();
  out.inserted_features = partition.inserted_features;
  out.seconds.emplace_back("partition", seconds_since(stage));
  return partition;
}

TileMapOptions tile_options_of(const MapPipelineOptions& options) {
  TileMapOptions tile_options;
  tile_options.method = options.disk_method;
  tile_options.max_cells = options.max_cells;
  tile_options.progress = options.progress;
  // Every tile embedding is certified before it is overlaid (issue 11, item 6).
  tile_options.certify_embedding = [](const Mesh& tile, const std::vector<Point_2>& uv) {
    return certify_disk_embedding(tile, uv).failure;
  };
  return tile_options;
}

void build_kanai(const Mesh& a, const Mesh& b, const FeaturePairs& pairs, const MapPipelineOptions& options,
                 MapPipelineResult& out) {
  const MeshPartition partition = partition_stage(a, b, pairs, options, out);
  auto stage = Clock::now();
  // Informative only (docs/map-format.md); the key order is part of the file's bytes.
  nlohmann::ordered_json recorded;
  recorded["method"] = "kanai";
  recorded["disk_method"] = to_string(options.disk_method);
  if (out.path_order == PathOrder::longer) recorded["path_order"] = "longer";  // A's, the default, is not written
  recorded["features"] = pairs.size();
  recorded["inserted_features"] = partition.inserted_features;
  const TileMapOptions tile_options = tile_options_of(options);
  report(options, std::to_string(partition.patches.size()) + " patches; embedding and overlaying the tiles");
  try {
    TileMapResult tiles = map_tiles(partition, a, b, recorded.dump(), tile_options);
    out.map = std::move(tiles.map);
    out.crossings = tiles.crossings;
    out.centroid_splits = tiles.centroid_splits;
    out.nodes_rounded_exactly = tiles.nodes_exact;
    out.same_triangulation_tiles = tiles.same_triangulation_tiles;
    if (tiles.same_triangulation_tiles > 0)
      report(options, std::to_string(tiles.same_triangulation_tiles) + " of " + std::to_string(partition.patches.size()) +
                          " patches are the same triangulation on A and B: B's tile drawn with A's embedding");
  } catch (const PreconditionError& e) {
    throw MapPipelineError(Stage::tiles, 1, e.what());
  }
  out.seconds.emplace_back("tiles", seconds_since(stage));
}

// The tile embedding from ISM's charts: border vertices on the circle as the tile
// layout puts them, patch vertices where the optimization left them, the centres the
// tile adds to split a face at the mean of their neighbours.
std::vector<Point_2> chart_embedding(const TileEmbeddingInput& in, const std::vector<Point_2>& chart) {
  const Mesh& tile = *in.tile;
  std::vector<Point_2> uv(tile.number_of_vertices(), Point_2(0, 0));
  std::vector<char> known(tile.number_of_vertices(), 0);
  for (const Vertex_index v : tile.vertices()) {
    if (tile.is_border(v)) {
      uv[v.idx()] = (*in.boundary)[v.idx()];
      known[v.idx()] = 1;
    } else if (in.refined_vertex[v.idx()] >= 0) {
      uv[v.idx()] = chart[static_cast<std::size_t>(in.refined_vertex[v.idx()])];
      known[v.idx()] = 1;
    }
  }
  for (const Vertex_index v : tile.vertices()) {
    if (known[v.idx()]) continue;
    double x = 0, y = 0, n = 0;
    for (const Vertex_index w : CGAL::vertices_around_target(tile.halfedge(v), tile)) {
      if (!known[w.idx()]) continue;
      x += uv[w.idx()].x();
      y += uv[w.idx()].y();
      n += 1;
    }
    if (n > 0) uv[v.idx()] = Point_2(x / n, y / n);
  }
  return uv;
}

void build_ism(const Mesh& a, const Mesh& b, const FeaturePairs& pairs, const MapPipelineOptions& options,
               MapPipelineResult& out) {
  const MeshPartition partition = partition_stage(a, b, pairs, options, out);
  MapPipelineResult::IsmReport ism;

  auto stage = Clock::now();
  std::array<ConstrainedSimplification, 2> simplified;
  for (int s = 0; s < 2; ++s) {
    report(options, std::string("simplifying mesh ") + (s == 0 ? "A" : "B") + " to its base mesh");
    SimplificationOptions simplification;
    simplification.progress = options.progress;
    simplified[s] = simplify_to_base(partition, s, simplification);
    if (!simplified[s].reached_base)
      throw MapPipelineError(Stage::simplification, s,
                             std::to_string(simplified[s].remaining_vertices) +
                                 " vertices cannot be collapsed without breaking the partition (link condition)");
    ism.strict_collapses[s] = simplified[s].strict_collapses;
    ism.relaxed_collapses[s] = simplified[s].relaxed_collapses;
  }
  out.seconds.emplace_back("simplify", seconds_since(stage));

  stage = Clock::now();
  report(options, "coarse-to-fine optimization");
  CoarseToFineOptions c2f;
  c2f.metric = options.metric;
  c2f.validate = options.ism_validate;
  c2f.threads = options.threads;
  c2f.slide_path_vertices = options.slide_path_vertices;
  c2f.cross_paths = options.cross_paths;
  c2f.reuse_slide_cells = options.reuse_slide_cells;
  c2f.certify_region = [](const std::vector<std::array<Point_2, 3>>& triangles) {
    return certify_chart_region(triangles).valid;
  };
  c2f.progress = options.progress;
  CoarseToFineResult optimized;
  try {
    optimized = optimize_coarse_to_fine(partition, simplified, c2f);
  } catch (const PreconditionError& e) {
    throw MapPipelineError(Stage::optimization, 1, e.what());
  }
  out.seconds.emplace_back("optimize", seconds_since(stage));
  // Where vertices crossed paths, the map's partition is the moved one, certified again
  // (the tile layout and the written map's certificate take it as their partition).
  MeshPartition moved;
  const MeshPartition* tiled = &partition;
  if (optimized.crossings_accepted > 0) {
    moved = partition;
    for (int s = 0; s < 2; ++s) {
      moved.side[s].path_vertices = optimized.path_vertices[s];
      moved.side[s].face_patch = optimized.face_patch[s];
    }
    const PartitionCertificate certificate = certify_partition(moved, a, b);
    if (!certificate.legal)
      throw MapPipelineError(Stage::optimization, certificate.failure_side, "the moved partition: " + certificate.failure);
    tiled = &moved;
  }

  stage = Clock::now();
  nlohmann::ordered_json recorded;
  recorded["method"] = "ism";
  recorded["metric"] = options.metric == IsmMetric::stretch ? "stretch" : "conformal";
  recorded["path_vertices"] = options.slide_path_vertices ? "slide" : "fixed";
  if (options.cross_paths) recorded["cross_paths"] = true;
  recorded["path_order"] = to_string(out.path_order);
  recorded["features"] = pairs.size();
  recorded["inserted_features"] = partition.inserted_features;
  TileMapOptions tile_options = tile_options_of(options);
  tile_options.embed = [&optimized](const TileEmbeddingInput& in) {
    return chart_embedding(in, optimized.chart[static_cast<std::size_t>(in.side)]);
  };
  tile_options.path_fractions = &optimized.path_fractions;
  report(options, "overlaying the optimized charts of " + std::to_string(partition.patches.size()) + " patches");
  try {
    TileMapResult tiles = map_tiles(*tiled, a, b, recorded.dump(), tile_options);
    out.map = std::move(tiles.map);
    out.crossings = tiles.crossings;
    out.centroid_splits = tiles.centroid_splits;
    out.nodes_rounded_exactly = tiles.nodes_exact;
    ism.tile_fallbacks = tiles.custom_fallbacks;
  } catch (const PreconditionError& e) {
    throw MapPipelineError(Stage::tiles, 1, e.what());
  }
  out.seconds.emplace_back("tiles", seconds_since(stage));

  // A mesh and a copy of it: when every patch is the same triangulation on A and B,
  // the given correspondence (each tile drawn once, algorithms/map/tile_map.h) is one
  // more candidate for ISM's objective, the symmetric stretch. For a rigid copy it is
  // the global minimum (1), which the descent only approaches, and two charts that
  // agree to within its tolerance overlay into slivers (docs/stress.md). A certified
  // map is preferred to an uncertified one; between two certified maps the lower
  // stretch wins, measured over as many triangles (none skipped as flat in doubles),
  // so a copy whose vertices moved keeps ISM's map where that is lower.
  const std::vector<char> same = same_triangulation_patches(*tiled);
  if (!same.empty() && std::all_of(same.begin(), same.end(), [](char c) { return c != 0; })) {
    stage = Clock::now();
    report(options, "every patch is the same triangulation on A and B: trying the given correspondence");
    nlohmann::ordered_json given = recorded;
    given["correspondence"] = "same triangulation";
    try {
      TileMapResult identity = map_tiles(*tiled, a, b, given.dump(), tile_options_of(options));
      const MapStretch optimized_stretch = map_stretch(out.map), given_stretch = map_stretch(identity.map);
      ism.stretch_optimized_map = optimized_stretch.symmetric;
      ism.stretch_same_triangulation = given_stretch.symmetric;
      MapCertifyOptions certify;
      certify.threads = options.threads;
      const bool lower = given_stretch.symmetric < optimized_stretch.symmetric &&
                         given_stretch.skipped <= optimized_stretch.skipped;
      // The optimized map's certificate is needed only when the given map is not lower.
      if (certify_map(identity.map, certify).valid && (lower || !certify_map(out.map, certify).valid)) {
        out.map = std::move(identity.map);
        out.crossings = identity.crossings;
        out.centroid_splits = identity.centroid_splits;
        out.nodes_rounded_exactly = identity.nodes_exact;
        out.same_triangulation_tiles = identity.same_triangulation_tiles;
        ism.tile_fallbacks = 0;  // the given map embeds no chart
        ism.kept_same_triangulation = true;
        recorded = std::move(given);
      }
    } catch (const PreconditionError& e) {
      report(options, std::string("the given correspondence gives no map (") + e.what() + "); the optimized charts' map stands");
    }
    out.seconds.emplace_back("same_triangulation", seconds_since(stage));
  }

  if (options.relaxation_passes > 0) {
    stage = Clock::now();
    // The moves keep a valid map valid, so they start only from a certified one.
    if (certify_map(out.map).valid) {
      report(options, "relaxing the map across its paths (" + std::to_string(options.relaxation_passes) + " passes)");
      MapRelaxationOptions relax;
      relax.passes = options.relaxation_passes;
      relax.threads = options.threads;
      if (!options.soft_features) {
        relax.fixed_a.assign(a.number_of_vertices(), false);
        relax.fixed_b.assign(b.number_of_vertices(), false);
        for (const auto& [va, vb] : pairs) relax.fixed_a[va] = true, relax.fixed_b[vb] = true;
      }
      relax.certify_step = [](const InterSurfaceMap& map, const std::vector<std::uint32_t>& faces_a) {
        return certify_faces(map, faces_a).valid;
      };
      relax.progress = options.progress;
      // Recorded first: the certificate of each step reads that the partition is gone.
      recorded["relaxation_passes"] = options.relaxation_passes;
      recorded["features_kind"] = options.soft_features ? "soft" : "hard";
      out.map.options_json = recorded.dump();
      ism.relaxation = relax_map(out.map, relax);
    } else {
      report(options, "the tile map does not certify; not relaxed");
    }
    out.seconds.emplace_back("relax", seconds_since(stage));
  }
  optimized.chart = {};
  ism.optimization = std::move(optimized);
  out.ism = std::move(ism);
}

std::vector<Point_3> certified_sphere_map(const Mesh& mesh, int side, SphereMethod method) {
  SphereMapOptions options;
  options.method = method;
  const SphereMap map = map_to_sphere(mesh, options);
  const EmbeddingCertificate certificate = certify_sphere_embedding(mesh, map.xyz);
  if (!certificate.valid) throw MapPipelineError(Stage::sphere_map, side, certificate.failure);
  return map.xyz;
}

void build_sphere(const Mesh& a, const Mesh& b, const MapPipelineOptions& options, MapPipelineResult& out) {
  int side = 0;
  for (const Mesh* mesh : {&a, &b}) {
    if (!CGAL::is_closed(*mesh) || euler_characteristic(*mesh) != 2)
      throw MapPipelineError(Stage::sphere_topology, side, "");
    ++side;
  }
  auto stage = Clock::now();
  report(options, "sphere maps of A and B");
  const std::vector<Point_3> xyz_a = certified_sphere_map(a, 0, options.sphere_method);
  const std::vector<Point_3> xyz_b = certified_sphere_map(b, 1, options.sphere_method);
  out.seconds.emplace_back("parameterize", seconds_since(stage));
  stage = Clock::now();
  report(options, "exact overlay on the sphere");
  const MutualTessellation m = overlay_sphere({a, xyz_a}, {b, xyz_b});
  out.crossings = m.crossings;
  out.seconds.emplace_back("overlay", seconds_since(stage));
  stage = Clock::now();
  nlohmann::ordered_json recorded;
  recorded["method"] = "sphere";
  recorded["sphere_method"] = to_string(options.sphere_method);
  try {
    out.map = map_from_overlay(m, OverlayDomain::sphere, a, b, recorded.dump(), &out.centroid_splits);
    out.nodes_rounded_exactly = m.nodes.size() + out.centroid_splits;  // no filter on the sphere
  } catch (const PreconditionError& e) {
    throw MapPipelineError(Stage::sphere_overlay, 1, e.what());
  }
  out.seconds.emplace_back("build_map", seconds_since(stage));
}

// The problem of the mesh at fault, naming the other mesh as `other`.
std::string problem_text(Stage stage, const std::string& other, const std::string& detail) {
  const std::string tail = detail.empty() ? "" : ": " + detail;
  switch (stage) {
    case Stage::partition: return "cannot be partitioned consistently with " + other + tail;
    case Stage::partition_legality: return "the partition with " + other + " is not legal" + tail;
    case Stage::simplification: return "cannot be simplified to the base mesh of its partition with " + other + tail;
    case Stage::optimization: return "the coarse-to-fine optimization with " + other + " failed" + tail;
    case Stage::tiles: return "the tile maps with " + other + " failed" + tail;
    case Stage::sphere_topology: return "--method sphere needs a closed genus-0 mesh (use --method kanai)";
    case Stage::sphere_map: return "no certified sphere map" + tail;
    case Stage::sphere_overlay: return "the sphere overlay with " + other + " gives no map" + tail;
  }
  return "failed" + tail;
}

}  // namespace

std::string to_string(PathOrder order) {
  return order == PathOrder::automatic ? "auto" : order == PathOrder::longer ? "longer" : "a";
}

PathOrder path_order_from_string(const std::string& name) {
  if (name == "a") return PathOrder::a_length;
  if (name == "longer") return PathOrder::longer;
  if (name == "auto") return PathOrder::automatic;
  throw PreconditionError("unknown path order '" + name + "' (auto, a or longer)");
}

MapMethod map_method_from_string(const std::string& name) {
  if (name == "kanai") return MapMethod::kanai;
  if (name == "sphere") return MapMethod::sphere;
  if (name == "ism") return MapMethod::ism;
  throw PreconditionError("unknown map method '" + name + "' (ism, kanai, sphere)");
}

std::string to_string(MapMethod method) {
  switch (method) {
    case MapMethod::kanai: return "kanai";
    case MapMethod::sphere: return "sphere";
    case MapMethod::ism: return "ism";
  }
  return "?";
}

MapPipelineError::MapPipelineError(Stage stage, int mesh, std::string detail)
    : PreconditionError(std::string("mesh ") + (mesh == 0 ? "A: " : "B: ") +
                        problem_text(stage, mesh == 0 ? "mesh B" : "mesh A", detail)),
      stage_(stage),
      mesh_(mesh),
      detail_(std::move(detail)) {}

InputError describe_failure(const MapPipelineError& e, const std::string& file_a, const std::string& file_b) {
  return InputError(e.mesh() == 0 ? file_a : file_b, problem_text(e.stage(), e.mesh() == 0 ? file_b : file_a, e.detail()));
}

MapPipelineResult compute_map(const Mesh& a, const Mesh& b, const FeaturePairs& features,
                              const MapPipelineOptions& options) {
  MapPipelineResult out;
  switch (options.method) {
    case MapMethod::kanai: build_kanai(a, b, features, options, out); break;
    case MapMethod::ism: build_ism(a, b, features, options, out); break;
    case MapMethod::sphere: build_sphere(a, b, options, out); break;
  }
  const auto stage = Clock::now();
  report(options, "certifying " + std::to_string(out.map.cell_count()) + " cells");
  out.certificate = certify_map(out.map);
  out.seconds.emplace_back("certify", seconds_since(stage));
  return out;
}

}  // namespace ism
