// Where the tests find the project's files and write theirs. The folders are compiled into
// paths.cpp alone, so that no other test file depends on where the checkout lies (a compiler
// cache then serves every other file to a checkout in another folder).
#pragma once

#include <string>

namespace facet::testing {

// tests/golden/, the golden images.
std::string golden_dir();
// examples/, the scene files and draw scripts.
std::string examples_dir();
// The build's test-output/ folder, for actual and diff images.
std::string test_output_dir();
// The build folder (build/<preset>/): the drop-in libraries, the GL test programs.
std::string build_dir();

}  // namespace facet::testing
