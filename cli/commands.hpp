// The `gerotor` command line over gerotor_core (and gerotor_cad, through the CAD module that `export`
// loads): the commands of command_table.hpp.
// Exit codes: 0 success; 1 I/O or internal error; 2 invalid design, design file or arguments.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace gerotor::cli {

inline constexpr int exit_ok = 0;
inline constexpr int exit_io_error = 1;
inline constexpr int exit_invalid = 2;
/// A study stopped by Ctrl-C: what it reached is reported and written, and the exit code says so (128 + SIGINT).
inline constexpr int exit_cancelled = 130;

/// The embedded example design (JSON text) and a label for it.
const char* default_design_json();
const char* default_design_name();

/// Runs the command line with the given arguments (argv[0] included), writing to out and err.
int run(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err);

}  // namespace gerotor::cli
