#include "experiments/runner/provenance.h"

#include <CGAL/version.h>
#include <gmp.h>

#include <Eigen/Core>
#include <thread>

#include "ism_version.h"
#include "kernel/io/read_file.h"
#include "kernel/mesh_hash.h"

namespace ism::experiments {

nlohmann::ordered_json build_provenance() {
  nlohmann::ordered_json j;
  j["ism_version"] = ISM_VERSION;
#if defined(__clang__)
  j["compiler"] = std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  j["compiler"] = std::string("gcc ") + __VERSION__;
#else
  j["compiler"] = "unknown";
#endif
  j["cgal"] = CGAL_VERSION_STR;
  j["eigen"] = std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
               std::to_string(EIGEN_MINOR_VERSION);
  j["gmp"] = gmp_version;
  j["build"] = ISM_BUILD_TYPE;
  j["cores"] = std::thread::hardware_concurrency();
  return j;
}

std::string file_hash(const std::string& path) {
  if (path.empty()) return "";
  return hash_hex(bytes_hash(io::read_file(path, "input file")));
}

}  // namespace ism::experiments
