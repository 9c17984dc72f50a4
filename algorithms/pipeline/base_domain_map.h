// A mesh's certified map onto a simple base domain, the first stage of remeshing and
// geometry images (Schreiner et al. 2004, slides 25-28), with the validation layer
// wired in: a genus-0 mesh gets a sphere embedding (algorithms/parameterization/
// sphere_map.h, its stretch optimized, then the tetrahedron or octahedron by central
// projection), a genus-1
// mesh a flat torus chart (torus_map.h), and either is certified exactly before anything
// is sampled through it.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "algorithms/parameterization/sphere_map.h"
#include "algorithms/remesh/base_domain.h"
#include "kernel/mesh.h"
#include "kernel/torus_chart.h"
#include "validation/embedding_certificate.h"

namespace ism {

struct BaseDomainMapOptions {
  SphereMapOptions sphere;
  // Genus 0: Sander et al.'s stretch optimization of the certified sphere map
  // (sphere_stretch.h), kept when it certifies too.
  bool optimize_sphere_stretch = true;
  std::function<void(const std::string&)> progress;  // one line per stage, may be empty
};

struct BaseDomainMap {
  BaseDomain domain = BaseDomain::octahedron;
  std::vector<Point_3> sphere_xyz;  // genus 0: the sphere embedding
  TorusChart torus;                 // genus 1: the flat torus chart
  std::string method;               // the parameterization that was certified (or tried last)
  std::vector<std::string> fallbacks;
  EmbeddingCertificate certificate;  // certificate.valid: the map may be sampled
};

// \throw PreconditionError when the mesh does not fit the domain (its genus, a
//        boundary, several components); a map that does not certify is returned with
//        certificate.valid == false.
BaseDomainMap certified_base_domain_map(const Mesh& mesh, BaseDomain domain, const BaseDomainMapOptions& options = {});

}  // namespace ism
