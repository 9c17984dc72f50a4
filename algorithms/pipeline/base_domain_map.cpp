#include "algorithms/pipeline/base_domain_map.h"

#include "algorithms/parameterization/sphere_stretch.h"
#include "algorithms/parameterization/torus_map.h"
#include "kernel/error.h"
#include "kernel/topology.h"

namespace ism {

BaseDomainMap certified_base_domain_map(const Mesh& mesh, BaseDomain domain, const BaseDomainMapOptions& options) {
  const auto say = [&options](const std::string& line) {
    if (options.progress) options.progress(line);
  };
  for (const Halfedge_index h : mesh.halfedges())
    if (mesh.is_border(h)) throw PreconditionError(std::string("the ") + to_string(domain) +
                                                   " needs a closed mesh (this one has a boundary)");
  const long long g = genus(mesh);
  if (g != domain_genus(domain))
    throw PreconditionError("genus " + std::to_string(g) + " does not fit the " + to_string(domain) +
                            " (genus " + std::to_string(domain_genus(domain)) +
                            "; tetrahedron and octahedron take genus 0, torus genus 1)");
  BaseDomainMap result;
  result.domain = domain;
  if (domain != BaseDomain::torus) {
    say("sphere embedding");
    const SphereMap map = map_to_sphere(mesh, options.sphere);
    say("certifying the sphere embedding exactly");
    result.sphere_xyz = map.xyz;
    result.method = std::string("sphere ") + to_string(map.method_used);
    result.fallbacks = map.fallbacks;
    result.certificate = certify_sphere_embedding(mesh, map.xyz);
    if (!result.certificate.valid || !options.optimize_sphere_stretch) return result;
    say("lowering the sphere embedding's stretch");
    const SphereStretch lower = reduce_sphere_stretch(mesh, map.xyz);
    say("certifying the optimized sphere embedding exactly");
    const EmbeddingCertificate certificate = certify_sphere_embedding(mesh, lower.xyz);
    if (!certificate.valid) {
      // Every move kept its faces positive, so this would take a covering of another
      // degree: not expected, but the certificate, not the optimizer, decides.
      result.fallbacks.push_back("stretch optimization: " + certificate.failure);
      return result;
    }
    result.sphere_xyz = lower.xyz;
    result.certificate = certificate;
    result.method += ", stretch optimized (" + std::to_string(lower.passes) + " passes)";
    return result;
  }
  // GGT's theorem holds for any positive symmetric weights; mean value weights keep
  // more of the shape, Tutte's uniform weights are the fallback when rounding breaks
  // the first (the certificate decides).
  for (const WeightScheme weights : {WeightScheme::mean_value, WeightScheme::uniform}) {
    say(std::string("flat torus map, ") + to_string(weights) + " weights");
    TorusMapOptions torus_options;
    torus_options.weights = weights;
    TorusMap map = map_to_flat_torus(mesh, torus_options);
    say("certifying the torus chart exactly");
    result.certificate = certify_torus_embedding(mesh, map.chart);
    result.torus = std::move(map.chart);
    result.method = std::string("flat torus, ") + to_string(weights) + " weights";
    if (result.certificate.valid) break;
    result.fallbacks.push_back(result.method + ": " + result.certificate.failure);
  }
  return result;
}

}  // namespace ism
