// Entry point of the `gerotor` command-line tool.
#include <csignal>
#include <iostream>

#include "commands.hpp"
#include "gerotor/process.hpp"

int main(int argc, char** argv) {
  // A closed pipe (`gerotor analyze | head -1`) makes the write fail with EPIPE, reported as an I/O
  // error (exit 1) like any other failed write, instead of killing the program with SIGPIPE (141).
  std::signal(SIGPIPE, SIG_IGN);
  gerotor::keep_freed_memory_for_reuse();  // studies analyse thousands of designs in one process
  std::vector<std::string> arguments(argv, argv + argc);
  return gerotor::cli::run(arguments, std::cout, std::cerr);
}
