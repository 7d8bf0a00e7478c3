// Shared helpers of the `gerotor` commands.
#include "support.hpp"

#include <csignal>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "commands.hpp"
#include "gerotor/design_io.hpp"
#include "gerotor/file_io.hpp"
#include "gerotor/text.hpp"

namespace gerotor::cli {

std::optional<LoadedDesign> load(const std::string& path, std::ostream& err, int& exit_code) {
  LoadedDesign loaded;
  loaded.label = path.empty() ? default_design_name() : path;
  Result<Design> parsed = path.empty() ? parse_design_json(default_design_json()) : read_design_file(path);
  if (!parsed) {
    report_diagnostics(err, "error", loaded.label, parsed.diagnostics());
    exit_code = exit_invalid;
    return std::nullopt;
  }
  loaded.design = std::move(parsed).value();
  return loaded;
}


void report_diagnostics(std::ostream& err, const std::string& prefix, const std::string& label, const Diagnostics& diagnostics) {
  for (const Diagnostic& d : diagnostics) {
    err << prefix << ": " << one_line_excerpt(label, 4096) << ": " << one_line_excerpt(d.rule, 200) << ": "
        << one_line_excerpt(d.message, 4096) << '\n';
  }
}

bool outputs_are_distinct(std::ostream& err, const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs) {
  const std::vector<std::string> clashes = output_path_clashes(inputs, outputs);
  for (const std::string& clash : clashes) err << "error: argument: " << one_line_excerpt(clash, 4096) << '\n';
  return clashes.empty();
}

void write_text_file(const std::filesystem::path& path, const std::string& text) { write_file_atomically(path, text); }

std::string read_text_file(const std::filesystem::path& path) {
  return read_file_bounded(path, std::size_t{1} << 30, "file");
}

/// Writes the text to the command's standard output; a failed write (a full disk, a closed pipe) is an
/// I/O error, not a success.
int emit(std::ostream& out, std::ostream& err, const std::string& text) {
  out << text;
  out.flush();
  if (!out) {
    err << "error: cannot write the results to standard output\n";
    return exit_io_error;
  }
  return exit_ok;
}

namespace {
std::atomic<bool> interrupted{false};
extern "C" void on_interrupt(int) {
  interrupted.store(true);
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C ends the program
}
}  // namespace

InterruptAsCancel::InterruptAsCancel() {
  interrupted.store(false);
  std::signal(SIGINT, on_interrupt);
}
InterruptAsCancel::~InterruptAsCancel() { std::signal(SIGINT, SIG_DFL); }
const std::atomic<bool>* InterruptAsCancel::flag() const { return &interrupted; }

}  // namespace gerotor::cli
