// The commands of `gerotor` as one table: each row names a command, describes it, adds its options
// (setup) and runs it once parsed (handler: check the arguments, call the core, emit what it returns).
// run() in commands.cpp registers the rows in order and calls the handler of the one given.
#pragma once

#include <iosfwd>
#include <vector>

#include "design_commands.hpp"
#include "exploration_commands.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace gerotor::cli {

/// Every table command's arguments; a command's setup and handler use only its own member.
struct Arguments {
  AnalyzeArguments analyze;
  CheckArguments check;
  ProfileArguments profile;
  ExportArguments export_;
  SweepArguments sweep;
  StudyArguments map, tolerance, optimize, merge;
};

struct Command {
  const char* name;
  const char* description;
  void (*setup)(CLI::App& command, Arguments& arguments);
  int (*handler)(Arguments& arguments, std::ostream& out, std::ostream& err);
};

/// The commands in the order `gerotor --help` lists them.
const std::vector<Command>& command_table();

}  // namespace gerotor::cli
