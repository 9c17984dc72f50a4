// Where tests find their data: the shared real meshes beside the checkout and the
// small fixtures inside tests/data. Missing shared data is a test failure, not a skip.
#pragma once

#include <string>

namespace ism::test {

inline std::string shared_mesh(const std::string& relative) {
  return std::string(ISM_SHARED_DIR) + "/data/meshes/" + relative;
}

inline std::string fixture(const std::string& relative) {
  return std::string(ISM_TEST_DATA_DIR) + "/" + relative;
}

}  // namespace ism::test
