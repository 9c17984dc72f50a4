// The map certificate as JSON, one shape for `ism map`, `ism certify` and the
// experiments runner.
#pragma once

#include <nlohmann/json.hpp>

#include "validation/map_certificate.h"

namespace ism::cli {

nlohmann::ordered_json certificate_summary(const MapCertificate& certificate);

}  // namespace ism::cli
