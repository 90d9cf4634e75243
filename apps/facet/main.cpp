// The `facet` executable: forwards to cli::run.
#include <iostream>

#include "cli.hpp"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  return facet::cli::run(args, std::cout, std::cerr);
}
