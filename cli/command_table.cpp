// The table of study commands (see command_table.hpp).
#include "command_table.hpp"

#include <ostream>

namespace gerotor::cli {

const std::vector<Command>& command_table() {
  static const std::vector<Command> table = {
      {"map",
       "Feasible-region map over two design parameters: which designs are valid, which rule bounds the region, and a metric "
       "inside it (CSV/JSON and SVG).",
       [](CLI::App& command, Arguments& a) { setup_map(command, a.map); },
       [](Arguments& a, std::ostream& out, std::ostream& err) { return run_map(a.map, out, err); }},
      {"tolerance",
       "Monte Carlo tolerance analysis over the design file's \"tolerances\": distributions, percentiles, worst cases and what "
       "drives the spread.",
       [](CLI::App& command, Arguments& a) { setup_tolerance(command, a.tolerance); },
       [](Arguments& a, std::ostream& out, std::ostream& err) { return run_tolerance(a.tolerance, out, err); }},
      {"optimize",
       "Multi-objective optimisation (NSGA-II): meet a target displacement inside a largest outer diameter, maximise total "
       "efficiency, minimise flow irregularity.",
       [](CLI::App& command, Arguments& a) { setup_optimize(command, a.optimize); },
       [](Arguments& a, std::ostream& out, std::ostream& err) { return run_optimize(a.optimize, out, err); }},
      {"merge",
       "Join the shards of a sweep, map, tolerance study or optimisation (their JSON files, any order) and write the outputs of "
       "the whole study.",
       [](CLI::App& command, Arguments& a) { setup_merge(command, a.merge); },
       [](Arguments& a, std::ostream& out, std::ostream& err) { return run_merge(a.merge, out, err); }},
  };
  return table;
}

}  // namespace gerotor::cli
