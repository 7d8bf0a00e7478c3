// The design-exploration commands of `gerotor`: map (feasible regions), tolerance (Monte Carlo),
// optimize (NSGA-II Pareto fronts) and merge (joins the shards of any of them and of sweeps).
#pragma once

#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gerotor/file_io.hpp"
#include "gerotor/result.hpp"

namespace CLI {
class App;
class Option;
}

namespace gerotor::cli {

struct ExplorationCommands;
struct ExplorationCommandsDeleter {
  void operator()(ExplorationCommands* commands) const;
};
using ExplorationCommandsPtr = std::unique_ptr<ExplorationCommands, ExplorationCommandsDeleter>;

/// Adds the subcommands and their options to the app.
ExplorationCommandsPtr add_exploration_commands(CLI::App& app);
/// After parsing: runs the one that was given and returns its exit code, or nullopt if none was.
std::optional<int> run_exploration_commands(ExplorationCommands& commands, std::ostream& out, std::ostream& err);

// Argument checks every study command shares (sweep, map, tolerance, optimize, merge). Each prints one
// "error: argument: …" line per problem to err (exit code 2 for the caller).

/// The --metric help of sweep and map: one line per metric of the study metrics table (name, description, unit).
std::string study_metric_help();
/// `--threads`: a whole number from 0 (all cores) to max_study_threads; nullopt (and the message) otherwise.
std::optional<int> parse_threads_argument(const std::string& text, std::ostream& err);
/// False when one of these (path) options was given an empty value, e.g. `--csv ""`.
bool refuse_empty_paths(const std::vector<const CLI::Option*>& options, std::ostream& err);
/// False when an output is one of the inputs or two outputs are one file (gerotor::output_path_clashes);
/// checked before anything is written.
bool refuse_clashing_paths(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs, std::ostream& err);
/// The study's failure: argument rules (axes, shards, settings) as "error: argument: MESSAGE", the
/// design's own rules as "invalid design: LABEL: RULE: MESSAGE".
void print_study_failure(std::ostream& err, const std::string& label, const Diagnostics& diagnostics);

}  // namespace gerotor::cli
