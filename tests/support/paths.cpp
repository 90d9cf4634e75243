// The folders of paths.hpp, from the definitions the build gives this file.
#include "support/paths.hpp"

namespace facet::testing {

std::string golden_dir() {
  return FACET_GOLDEN_DIR;
}

std::string examples_dir() {
  return FACET_EXAMPLES_DIR;
}

std::string test_output_dir() {
  return FACET_TEST_OUTPUT_DIR;
}

std::string build_dir() {
  return FACET_BUILD_DIR;
}

}  // namespace facet::testing
