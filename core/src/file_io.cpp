// Bounded reads and atomic writes of whole files (POSIX: open/fstat/read; an O_TMPFILE file, or
// mkstemps where that is not available, then fsync and rename).
#include "gerotor/file_io.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "gerotor/text.hpp"

namespace gerotor {
namespace {

std::string os_reason(int error_number) { return std::strerror(error_number); }

/// Closes a file descriptor when it leaves scope.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  [[nodiscard]] int get() const { return fd_; }
  /// Closes now and reports the error close() gave (0 if none).
  int close_now() {
    const int result = ::close(fd_);
    fd_ = -1;
    return result == 0 ? 0 : errno;
  }

 private:
  int fd_;
};

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISFIFO(mode)) return "a pipe";
  return "not a regular file";
}

/// Writes all of `text` to fd; returns 0 or the errno of the failed write.
int write_all(int fd, std::string_view text) {
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    written += static_cast<std::size_t>(n);
  }
  return 0;
}

}  // namespace

std::string read_file_bounded(const std::filesystem::path& path, std::size_t max_bytes, std::string_view what) {
  const std::string name = path.string();
  const std::string label = std::string(what) + " '" + name + "'";
  // O_NONBLOCK: opening a FIFO without a writer must not wait for one.
  const int fd = ::open(name.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) throw FileError("cannot open " + label + ": " + os_reason(errno));
  Descriptor file(fd);
  struct stat info {};
  if (::fstat(fd, &info) != 0) throw FileError("cannot read " + label + ": " + os_reason(errno));
  if (!S_ISREG(info.st_mode) && !S_ISFIFO(info.st_mode)) {
    throw FileError("cannot read " + label + ": it is " + kind_of(info.st_mode) + ", not a file");
  }
  // Reads block from here on (a pipe with a writer delivers its data; one without ends at once).
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  if (S_ISREG(info.st_mode) && static_cast<std::uintmax_t>(info.st_size) > max_bytes) {
    throw FileError(strprintf("%s has %jd bytes; at most %zu are accepted", label.c_str(),
                              static_cast<std::intmax_t>(info.st_size), max_bytes),
                    FileError::Kind::too_large);
  }
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw FileError("cannot read " + label + ": " + os_reason(errno));
    }
    if (n == 0) break;
    if (text.size() + static_cast<std::size_t>(n) > max_bytes) {
      throw FileError(strprintf("%s is larger than %zu bytes, the most accepted", label.c_str(), max_bytes),
                      FileError::Kind::too_large);
    }
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return text;
}

void write_file_atomically(const std::filesystem::path& path, std::string_view text) {
  FileReplacement replacement(path);
  if (replacement.in_place()) {
    // A device or pipe (/dev/stdout, /dev/null, a FIFO) cannot be replaced: write into it.
    const int fd = ::open(replacement.path().c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) throw FileError("cannot write '" + path.string() + "': " + os_reason(errno));
    Descriptor out(fd);
    if (const int e = write_all(fd, text); e != 0) throw FileError("cannot write '" + path.string() + "': " + os_reason(e));
    if (const int e = out.close_now(); e != 0) throw FileError("cannot write '" + path.string() + "': " + os_reason(e));
    return;
  }
  if (const int e = write_all(replacement.descriptor(), text); e != 0) {
    throw FileError("cannot write '" + path.string() + "': " + os_reason(e));  // the destructor removes the temporary
  }
  replacement.commit();
}

FileReplacement::FileReplacement(const std::filesystem::path& target) : target_(target) {
  if (target.empty()) throw FileError("cannot write a file with an empty name");
  resolved_ = target;
  std::error_code error;
  // A symbolic link is followed: the file it points to is replaced, the link stays.
  if (std::filesystem::is_symlink(resolved_, error)) {
    const auto canonical = std::filesystem::canonical(resolved_, error);
    if (!error) resolved_ = canonical;
  }
  struct stat existing {};
  exists_ = ::stat(resolved_.c_str(), &existing) == 0;
  if (exists_ && S_ISDIR(existing.st_mode)) throw FileError("cannot write '" + target.string() + "': it is a directory");
  if (exists_ && !S_ISREG(existing.st_mode)) {
    in_place_ = true;  // a device or pipe (/dev/null, a FIFO): written into, never replaced
    temporary_ = resolved_;
    return;
  }
  if (exists_) {
    mode_ = existing.st_mode & 07777;
  } else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode_ = 0666 & ~mask;
  }
  const std::string directory = resolved_.has_parent_path() ? resolved_.parent_path().string() : std::string(".");

  // First choice: an unnamed file in the target's directory (O_TMPFILE), reached by writers through
  // /proc/self/fd/N and given a name only once it is complete and on disk, so that even a kill -9
  // leaves nothing behind. Where the file system (or /proc) does not allow it, a named temporary file
  // that every failure path removes.
  const int unnamed = ::open(directory.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, static_cast<mode_t>(mode_));
  if (unnamed >= 0) {
    const std::string fd_path = "/proc/self/fd/" + std::to_string(unnamed);
    if (::access(fd_path.c_str(), W_OK) == 0) {
      fd_ = unnamed;
      unnamed_ = true;
      temporary_ = fd_path;
      return;
    }
    ::close(unnamed);
  } else if (errno == ENOENT) {
    throw FileError("cannot write '" + target.string() + "': " + os_reason(ENOENT) + " (no directory '" + directory + "')");
  } else if (errno != EOPNOTSUPP && errno != EISDIR && errno != EINVAL) {
    throw FileError("cannot write '" + target.string() + "': " + os_reason(errno));
  }
  std::string name = resolved_.string() + ".XXXXXX" + temporary_file_suffix;
  const int fd = ::mkstemps(name.data(), static_cast<int>(std::strlen(temporary_file_suffix)));
  if (fd < 0) throw FileError("cannot write '" + target.string() + "': " + os_reason(errno));
  fd_ = fd;
  temporary_ = name;
}

FileReplacement::~FileReplacement() {
  if (!done_) discard();
}

void FileReplacement::discard() noexcept {
  if (done_) return;
  done_ = true;
  if (in_place_) return;
  if (fd_ >= 0) ::close(fd_);  // an unnamed file vanishes with its last descriptor
  fd_ = -1;
  if (!unnamed_) ::unlink(temporary_.c_str());
}

void FileReplacement::commit() {
  if (done_) return;
  if (in_place_) {
    done_ = true;
    return;
  }
  auto fail = [&](const char* verb, int error_number) {
    discard();
    throw FileError(std::string("cannot ") + verb + " '" + target_.string() + "': " + os_reason(error_number));
  };
  // The temporary file was made 0600 (mkstemps) or by a writer's open; give it the target's mode.
  if (::fchmod(fd_, static_cast<mode_t>(mode_)) != 0) fail("write", errno);
  if (::fsync(fd_) != 0) fail("write", errno);
  if (unnamed_) {
    // Name it (a unique name beside the target) for the instant before the rename.
    for (int attempt = 0;; ++attempt) {
      const std::string named = resolved_.string() + strprintf(".%d-%d", static_cast<int>(::getpid()), attempt) +
                                temporary_file_suffix;
      if (::linkat(AT_FDCWD, temporary_.c_str(), AT_FDCWD, named.c_str(), AT_SYMLINK_FOLLOW) != 0) {
        if (errno == EEXIST && attempt < 100) continue;
        fail("write", errno);
      }
      if (::rename(named.c_str(), resolved_.c_str()) != 0) {
        const int e = errno;
        ::unlink(named.c_str());
        fail("replace", e);
      }
      break;
    }
    const int closed = ::close(fd_);
    fd_ = -1;
    done_ = true;
    if (closed != 0) throw FileError("cannot write '" + target_.string() + "': " + os_reason(errno));
    return;
  }
  const int closed = ::close(fd_);
  fd_ = -1;
  if (closed != 0) fail("write", errno);
  if (::rename(temporary_.c_str(), resolved_.c_str()) != 0) fail("replace", errno);
  done_ = true;
}

bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
  if (a.empty() || b.empty()) return false;
  std::error_code error;
  if (std::filesystem::exists(a, error) && std::filesystem::exists(b, error)) {
    const bool equal = std::filesystem::equivalent(a, b, error);
    if (!error) return equal;
  }
  const auto normal_a = std::filesystem::weakly_canonical(std::filesystem::absolute(a, error), error);
  const auto normal_b = std::filesystem::weakly_canonical(std::filesystem::absolute(b, error), error);
  return normal_a == normal_b;
}

std::vector<std::string> output_path_clashes(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs) {
  std::vector<std::string> clashes;
  // Writing into a device or pipe (/dev/stdout, /dev/null) destroys nothing; such outputs may repeat.
  auto replaceable = [](const std::filesystem::path& path) {
    std::error_code error;
    const auto status = std::filesystem::status(path, error);
    return error || !std::filesystem::exists(status) || std::filesystem::is_regular_file(status);
  };
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const NamedPath& output = outputs[i];
    if (output.path.empty()) continue;
    for (const NamedPath& input : inputs) {
      if (!input.path.empty() && same_file(input.path, output.path)) {
        clashes.push_back(strprintf("%s '%s' is the %s '%s': refusing to overwrite an input", output.role.c_str(),
                                    output.path.string().c_str(), input.role.c_str(), input.path.string().c_str()));
      }
    }
    if (!replaceable(output.path)) continue;
    for (std::size_t j = 0; j < i; ++j) {
      if (!outputs[j].path.empty() && same_file(outputs[j].path, output.path)) {
        clashes.push_back(strprintf("%s '%s' and %s '%s' are the same file: each output needs its own",
                                    outputs[j].role.c_str(), outputs[j].path.string().c_str(), output.role.c_str(),
                                    output.path.string().c_str()));
      }
    }
  }
  return clashes;
}

}  // namespace gerotor
