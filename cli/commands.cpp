// The `gerotor` command line: builds the app from the command table (command_table.hpp), parses, and
// calls the handler of the command given.
#include "commands.hpp"

#include <algorithm>
#include <ostream>
#include <stdexcept>
#include <utility>

#include <CLI/CLI.hpp>

#include "command_table.hpp"
#include "gerotor/text.hpp"
#include "support.hpp"

namespace gerotor::cli {

int run(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err) {
  CLI::App app{"Gerotor Studio: design and fast analysis of trochoidal gerotor pumps.\n"
               "Without a design file, commands use the embedded example (examples/aerospace-fuel-pump.json).\n"
               "Exit codes: 0 ok, 1 I/O or internal error, 2 invalid design, file or arguments, 130 a study stopped by Ctrl-C.",
               "gerotor"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "gerotor 0.1.0");

  // A first word that is neither an option nor a command gets its own message (CLI11 would only say
  // that a subcommand is required). The message lists the commands in its own, older order.
  const std::vector<Command>& table = command_table();
  if (arguments.size() > 1 && !arguments[1].empty() && arguments[1][0] != '-' &&
      std::none_of(table.begin(), table.end(), [&](const Command& command) { return arguments[1] == command.name; })) {
    err << "error: unknown command '" << arguments[1]
        << "' (commands: analyze, check, profile, sweep, export, map, tolerance, optimize, merge)\n"
        << "Run 'gerotor --help' for usage.\n";
    return exit_invalid;
  }

  Arguments table_arguments;
  std::vector<std::pair<const Command*, CLI::App*>> commands;
  for (const Command& command : table) {
    commands.emplace_back(&command, app.add_subcommand(command.name, command.description));
    command.setup(*commands.back().second, table_arguments);
  }

  std::vector<std::string> reversed(arguments.rbegin(), arguments.rend());
  if (!reversed.empty()) reversed.pop_back();  // argv[0]
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    return emit(out, err, app.help());  // help that cannot be written (a full disk) is not a success
  } catch (const CLI::CallForAllHelp&) {
    return emit(out, err, app.help("", CLI::AppFormatMode::All));
  } catch (const CLI::CallForVersion&) {
    return emit(out, err, "gerotor 0.1.0\n");
  } catch (const CLI::ParseError& error) {
    // A subcommand's --help arrives here as CallForHelp too; everything else is a usage error.
    if (error.get_exit_code() == 0) {
      return emit(out, err, app.get_subcommands().empty() ? app.help() : app.get_subcommands().front()->help());
    }
    err << "error: argument: " << one_line_excerpt(error.what(), 4096) << "\nRun 'gerotor --help' for usage.\n";
    return exit_invalid;
  }

  try {
    for (const auto& [command, parsed] : commands) {
      if (parsed->parsed()) return command->handler(table_arguments, out, err);
    }
  } catch (const std::exception& error) {
    err << "error: " << error.what() << '\n';
    return exit_io_error;
  }
  return exit_ok;
}

}  // namespace gerotor::cli
