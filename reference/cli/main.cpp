// The granrad program (reference/cli/cli.hpp).
#include <iostream>

#include "reference/cli/cli.hpp"

int main(int argc, char** argv) {
  return granrad::granrad_main(std::vector<std::string>(argv, argv + argc), std::cout, std::cerr);
}
