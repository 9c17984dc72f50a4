// How the CLI reports the map certificate: one JSON shape for `ism map`, `ism certify`
// and the experiments runner, and the one-line refusal of morph and transfer.
#pragma once

#include <nlohmann/json.hpp>

#include "validation/embedding_certificate.h"
#include "validation/map_certificate.h"

namespace ism::cli {

nlohmann::ordered_json certificate_summary(const MapCertificate& certificate);

// The keys of an embedding certificate (`ism param`, `ism remesh`, `ism geometry-image`)
// for a domain "disk", "sphere" or "torus": the disk's boundary checks, the sphere's
// and the torus's covering degree.
nlohmann::ordered_json embedding_certificate_summary(const EmbeddingCertificate& c, const std::string& domain);

// Morph and transfer use only certified maps: false (after one line on stderr naming
// the failed check) when `map`, read from `file`, does not certify against its own
// embedded meshes.
bool certified_for_use(const InterSurfaceMap& map, const std::string& file);

}  // namespace ism::cli
