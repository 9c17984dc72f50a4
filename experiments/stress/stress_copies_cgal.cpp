// The copies that need CGAL's heavy mesh-processing templates, kept in one translation
// unit (compile time).
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include "experiments/stress/stress_copies.h"

namespace ism::experiments {

Mesh isotropically_remeshed(const Mesh& mesh, double target_edge_length, unsigned iterations) {
  Mesh out = mesh;
  CGAL::Polygon_mesh_processing::isotropic_remeshing(faces(out), target_edge_length, out,
                                                     CGAL::parameters::number_of_iterations(iterations));
  out.collect_garbage();
  return out;
}

Mesh decimated(const Mesh& mesh, std::size_t edge_count) {
  Mesh out = mesh;
  CGAL::Surface_mesh_simplification::Count_stop_predicate<Mesh> stop(edge_count);
  CGAL::Surface_mesh_simplification::edge_collapse(out, stop);
  out.collect_garbage();
  return out;
}

}  // namespace ism::experiments
