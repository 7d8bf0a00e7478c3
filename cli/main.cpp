// Entry point of the `gerotor` command-line tool.
#include <iostream>

#include "commands.hpp"

int main(int argc, char** argv) {
  std::vector<std::string> arguments(argv, argv + argc);
  return gerotor::cli::run(arguments, std::cout, std::cerr);
}
