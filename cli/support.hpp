// Helpers every `gerotor` command shares: loading a design (or the embedded example), writing
// files and standard output as I/O errors are reported, and Ctrl-C as a cancel for long studies.
#pragma once

#include <atomic>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "gerotor/design.hpp"
#include "gerotor/file_io.hpp"
#include "gerotor/result.hpp"

namespace gerotor::cli {

/// A loaded design with the label used in messages.
struct LoadedDesign {
  Design design;
  std::string label;
};

/// Loads `path` (or the embedded default when empty). Reports problems to err and returns nullopt,
/// setting exit_code.
std::optional<LoadedDesign> load(const std::string& path, std::ostream& err, int& exit_code);

/// Prints one line per diagnostic, "<prefix>: <label>: <rule>: <message>", with any line break or
/// control character in the label or message escaped (a diagnostic is always one line).
void report_diagnostics(std::ostream& err, const std::string& prefix, const std::string& label, const Diagnostics& diagnostics);

/// Checks the outputs of one command before anything is written: none is an input, no two are the
/// same file. Prints one line per clash and returns false when there is any.
bool outputs_are_distinct(std::ostream& err, const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs);

/// Writes a whole text file; throws std::runtime_error (exit code 1) when it cannot.
void write_text_file(const std::filesystem::path& path, const std::string& text);
/// Reads a whole text file (at most 1 GiB); throws std::runtime_error when it cannot.
std::string read_text_file(const std::filesystem::path& path);

/// Writes the text to the command's standard output; a failed write (a full disk, a closed pipe) is an
/// I/O error, not a success.
int emit(std::ostream& out, std::ostream& err, const std::string& text);

/// While alive, the first Ctrl-C (SIGINT) sets the flag (a study stops and reports what it has); the
/// second one ends the program as usual.
class InterruptAsCancel {
 public:
  InterruptAsCancel();
  ~InterruptAsCancel();
  InterruptAsCancel(const InterruptAsCancel&) = delete;
  InterruptAsCancel& operator=(const InterruptAsCancel&) = delete;
  [[nodiscard]] const std::atomic<bool>* flag() const;
};

}  // namespace gerotor::cli
