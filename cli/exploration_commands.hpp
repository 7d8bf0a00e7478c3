// The design-exploration commands of `gerotor`: map (feasible regions), tolerance (Monte Carlo),
// optimize (NSGA-II Pareto fronts) and merge (joins the shards of any of them and of sweeps).
#pragma once

#include <iosfwd>
#include <memory>
#include <optional>

namespace CLI {
class App;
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

}  // namespace gerotor::cli
