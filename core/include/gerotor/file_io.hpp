// Whole-file reading and writing that never hangs, never grows without bound and never loses a file.
//
// Reading caps what is *read*, not what stat() says, so /dev/zero, a FIFO or a growing file ends with
// a clear error; a FIFO is opened without blocking (no writer: an empty read, not a hang); directories
// and other non-readable kinds are refused by name.
//
// Writing goes to an unnamed temporary file in the target's directory (Linux O_TMPFILE), is flushed to
// disk, given a name and renamed over the target: a kill -9 or a full disk leaves the old file intact
// and nothing else behind. Where the file system has no O_TMPFILE, the temporary file is named
// `<target>.XXXXXX.saving` and every failure removes it. Errors name the file and the OS reason. A new file gets the usual permissions (0666 less
// the umask); a replaced file keeps its own.
//
// All failures throw gerotor::FileError (a std::runtime_error) whose message names the file and the
// OS reason; the CLI turns it into exit code 1, the GUI into a message box.
#pragma once

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace gerotor {

class FileError : public std::runtime_error {
 public:
  enum class Kind { io, too_large };
  explicit FileError(const std::string& message, Kind kind = Kind::io) : std::runtime_error(message), kind_(kind) {}
  /// too_large: the content is over the cap (a property of the file, not of the system).
  [[nodiscard]] Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

/// Reads a whole file of at most max_bytes bytes. `what` names the kind of file in messages
/// ("design file", "data file", …). Throws FileError.
std::string read_file_bounded(const std::filesystem::path& path, std::size_t max_bytes,
                              std::string_view what = "file");

/// Writes `text` atomically to `path` (temporary file beside it, fsync, rename). Throws FileError.
void write_file_atomically(const std::filesystem::path& path, std::string_view text);

/// Suffix of the temporary files write_file_atomically() makes (and removes on failure).
inline constexpr const char* temporary_file_suffix = ".saving";

/// For writers that only take a path (OpenCASCADE's STEP, IGES and STL writers): a temporary file in
/// the target's directory to write to (unnamed, O_TMPFILE, reached as /proc/self/fd/N; or where that
/// is not possible `<target>.XXXXXX.saving`, made by mkstemps), and commit() to
/// flush it to disk and rename it over the target, with the same guarantees as write_file_atomically:
/// a kill -9 or a full disk leaves the old file intact. Destroying it uncommitted removes the
/// temporary file, so every failure path (an exception included) cleans up. A symbolic link is
/// followed; a target that exists and is not a regular file (a device, a pipe) cannot be replaced and
/// is written in place: path() is then the target itself. Throws FileError naming the target and the
/// OS reason.
class FileReplacement {
 public:
  explicit FileReplacement(const std::filesystem::path& target);
  ~FileReplacement();
  FileReplacement(const FileReplacement&) = delete;
  FileReplacement& operator=(const FileReplacement&) = delete;

  /// Where the writer writes: the temporary file (or the target itself when written in place).
  [[nodiscard]] const std::filesystem::path& path() const { return temporary_; }
  /// True when the target is a device or pipe written in place (nothing to rename).
  [[nodiscard]] bool in_place() const { return in_place_; }
  /// The temporary file's descriptor, open for reading and writing (-1 when in_place()).
  [[nodiscard]] int descriptor() const { return fd_; }
  /// Gives the file the target's mode (a new file: 0666 less the umask), fsyncs it and renames it
  /// over the target; on failure removes it and throws FileError. Only the first call does anything.
  void commit();
  /// Removes the temporary file now (what the destructor does if commit() was not called).
  void discard() noexcept;

 private:
  std::filesystem::path target_;     ///< as the caller named it (for messages)
  std::filesystem::path resolved_;   ///< the file replaced (a symbolic link followed)
  std::filesystem::path temporary_;
  int fd_ = -1;
  bool in_place_ = false;
  bool unnamed_ = false;  ///< an O_TMPFILE file: path() is /proc/self/fd/N, no name until commit()
  bool exists_ = false;
  unsigned mode_ = 0;
  bool done_ = false;
};

/// True when both paths name the same file: the same inode if both exist, else the same absolute
/// normalised path (so "out.csv" and "./out.csv" match before either exists).
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

/// A path that one command reads or writes, with the role shown in messages ("--csv", "design file").
struct NamedPath {
  std::string role;
  std::filesystem::path path;
};

/// Checks that no output is one of the inputs and that no two outputs are the same file; empty paths
/// are ignored. Returns one message per clash (empty: none), naming both roles and the path.
std::vector<std::string> output_path_clashes(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs);

}  // namespace gerotor
