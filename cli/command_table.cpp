// The table of `gerotor`'s commands (see command_table.hpp).
#include "command_table.hpp"

#include <ostream>

namespace gerotor::cli {
namespace {

/// A row whose setup and handler take only the command's own member of Arguments.
template <auto member, auto setup, auto handler>
Command row(const char* name, const char* description) {
  return {name, description, [](CLI::App& command, Arguments& a) { setup(command, a.*member); },
          [](Arguments& a, std::ostream& out, std::ostream& err) { return handler(a.*member, out, err); }};
}

}  // namespace

const std::vector<Command>& command_table() {
  static const std::vector<Command> table = {
      row<&Arguments::analyze, setup_analyze, run_analyze>(
          "analyze", "Analyse a design: validity, geometry, chamber volumes over a revolution, displacement, theoretical flow "
                     "and ripple."),
      row<&Arguments::check, setup_check, run_check>("check", "Validate a design file only: one line per violated rule."),
      row<&Arguments::profile, setup_profile, run_profile>(
          "profile", "Draw both rotors, the chambers coloured by volume and the contact points at one shaft angle, as SVG."),
      row<&Arguments::export_, setup_export, run_export>(
          "export", "Export both rotors at a shaft angle as solids: STEP (exact arcs and B-splines) and STL (meshed to a "
                    "chordal deviation)."),
      row<&Arguments::sweep, setup_sweep, run_sweep>(
          "sweep", "Evaluate a design over one or two parameter axes (in parallel) and write CSV/JSON and an SVG heat map or "
                   "line plot."),
      row<&Arguments::map, setup_map, run_map>(
          "map", "Feasible-region map over two design parameters: which designs are valid, which rule bounds the region, and "
                 "a metric inside it (CSV/JSON and SVG)."),
      row<&Arguments::tolerance, setup_tolerance, run_tolerance>(
          "tolerance", "Monte Carlo tolerance analysis over the design file's \"tolerances\": distributions, percentiles, "
                       "worst cases and what drives the spread."),
      row<&Arguments::optimize, setup_optimize, run_optimize>(
          "optimize", "Multi-objective optimisation (NSGA-II): meet a target displacement inside a largest outer diameter, "
                      "maximise total efficiency, minimise flow irregularity."),
      row<&Arguments::merge, setup_merge, run_merge>(
          "merge", "Join the shards of a sweep, map, tolerance study or optimisation (their JSON files, any order) and write "
                   "the outputs of the whole study."),
  };
  return table;
}

}  // namespace gerotor::cli
