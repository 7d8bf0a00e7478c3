// Whole-file I/O that never hangs, never grows without bound and never loses a file: reads capped on
// what is read (devices, pipes), atomic writes that survive kill -9 and a full disk, output clashes.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <functional>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "gerotor/file_io.hpp"

namespace gerotor {
namespace {

namespace fs = std::filesystem;

/// A fresh empty directory, removed at the end of the test.
class TemporaryDirectory {
 public:
  TemporaryDirectory() {
    std::string name = (fs::temp_directory_path() / "gerotor-file-io-XXXXXX").string();
    if (::mkdtemp(name.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = name;
  }
  ~TemporaryDirectory() {
    std::error_code error;
    fs::remove_all(path_, error);
  }
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  [[nodiscard]] const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::vector<std::string> names_in(const fs::path& directory) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(directory)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(FileIo, WritesAndReadsBack) {
  TemporaryDirectory dir;
  const fs::path file = dir.path() / "out.csv";
  write_file_atomically(file, "a,b\n1,2\n");
  EXPECT_EQ(read_file_bounded(file, 1000), "a,b\n1,2\n");
  write_file_atomically(file, "replaced\n");
  EXPECT_EQ(contents(file), "replaced\n");
  EXPECT_EQ(names_in(dir.path()), std::vector<std::string>{"out.csv"});  // nothing else left beside it
}

TEST(FileIo, NewFileGetsUsualModeAndReplacedFileKeepsItsOwn) {
  TemporaryDirectory dir;
  const mode_t old_mask = ::umask(022);
  const fs::path file = dir.path() / "new.json";
  write_file_atomically(file, "{}");
  struct stat info {};
  ASSERT_EQ(::stat(file.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0644u);  // not the 0600 of a temporary file
  ASSERT_EQ(::chmod(file.c_str(), 0640), 0);
  write_file_atomically(file, "{\"a\": 1}");
  ASSERT_EQ(::stat(file.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0640u);
  ::umask(old_mask);
}

TEST(FileIo, SymbolicLinkIsFollowedNotReplaced) {
  TemporaryDirectory dir;
  const fs::path real = dir.path() / "real.svg";
  const fs::path link = dir.path() / "link.svg";
  write_file_atomically(real, "old");
  fs::create_symlink(real, link);
  write_file_atomically(link, "new");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(contents(real), "new");
}

TEST(FileIo, DevicesAreWrittenInPlaceNeverReplaced) {
  // Replacing /dev/null by a regular file (as root) would break the machine; it is written into.
  write_file_atomically("/dev/null", "discarded");
  struct stat info {};
  ASSERT_EQ(::stat("/dev/null", &info), 0);
  EXPECT_TRUE(S_ISCHR(info.st_mode));
}

TEST(FileIo, WriteErrorsNameTheFileAndTheReason) {
  try {
    write_file_atomically("/nonexistent-dir/out.csv", "x");
    FAIL() << "expected a FileError";
  } catch (const FileError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("/nonexistent-dir/out.csv"), std::string::npos) << message;
    EXPECT_NE(message.find("No such file or directory"), std::string::npos) << message;
  }
  TemporaryDirectory dir;
  EXPECT_THROW(write_file_atomically(dir.path(), "x"), FileError);  // a directory
  EXPECT_THROW(write_file_atomically("", "x"), FileError);
}

/// Runs `body` in a child process with the file size limited to `limit` bytes (a stand-in for a full
/// disk that needs no privileges: writes beyond it fail with EFBIG); returns the child's exit status.
int in_child_with_file_size_limit(rlim_t limit, const std::function<int()>& body) {
  const pid_t child = ::fork();
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit rl{limit, limit};
    ::setrlimit(RLIMIT_FSIZE, &rl);
    ::_exit(body());
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 100 + WTERMSIG(status);
}

TEST(FileIo, FailedWriteLeavesTheOldFileAndNothingElse) {
  TemporaryDirectory dir;
  const fs::path file = dir.path() / "results.json";
  write_file_atomically(file, "the old results\n");
  const int status = in_child_with_file_size_limit(4096, [&] {
    try {
      write_file_atomically(file, std::string(1 << 20, 'x'));
      return 0;
    } catch (const FileError& error) {
      const std::string message = error.what();
      return message.find("File too large") != std::string::npos && message.find("results.json") != std::string::npos ? 3 : 4;
    }
  });
  EXPECT_EQ(status, 3) << "the write must fail with the OS reason and the file name";
  EXPECT_EQ(contents(file), "the old results\n");
  EXPECT_EQ(names_in(dir.path()), std::vector<std::string>{"results.json"});
}

TEST(FileIo, FullDiskOnASmallTmpfsLeavesTheOldFile) {
  TemporaryDirectory dir;
  if (::mount("tmpfs", dir.path().c_str(), "tmpfs", 0, "size=64k") != 0) {
    GTEST_SKIP() << "cannot mount a small tmpfs here (" << std::strerror(errno) << "); the file-size-limit test stands in";
  }
  const fs::path file = dir.path() / "pump.step";
  write_file_atomically(file, "old STEP\n");
  try {
    write_file_atomically(file, std::string(1 << 20, 's'));
    ADD_FAILURE() << "a 1 MiB write on a 64 KiB file system succeeded";
  } catch (const FileError& error) {
    EXPECT_NE(std::string(error.what()).find("No space left on device"), std::string::npos) << error.what();
  }
  EXPECT_EQ(contents(file), "old STEP\n");
  EXPECT_EQ(names_in(dir.path()), std::vector<std::string>{"pump.step"});
  ::umount(dir.path().c_str());
}

TEST(FileIo, KillDuringWriteLeavesEitherTheOldOrTheNewFileAndNothingElse) {
  TemporaryDirectory dir;
  const fs::path file = dir.path() / "sweep.csv";
  const std::string old_text = "old\n";
  const std::string new_text(64 << 20, 'n');
  int killed_mid_write = 0;
  for (int attempt = 0; attempt < 6; ++attempt) {
    write_file_atomically(file, old_text);
    const pid_t child = ::fork();
    if (child == 0) {
      try {
        write_file_atomically(file, new_text);
      } catch (...) {
        ::_exit(1);
      }
      ::_exit(0);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2 + 4 * attempt));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    const std::string now = contents(file);
    if (WIFSIGNALED(status)) {
      EXPECT_TRUE(now == old_text || now == new_text) << "a partial file of " << now.size() << " bytes";
      killed_mid_write += now == old_text ? 1 : 0;
    } else {
      EXPECT_EQ(now, new_text);
    }
    EXPECT_EQ(names_in(dir.path()), std::vector<std::string>{"sweep.csv"}) << "attempt " << attempt;
  }
  // With 64 MiB to write and the kill a few milliseconds after the start, most attempts land mid-write.
  EXPECT_GT(killed_mid_write, 0);
}

TEST(FileIo, ReadOfDevicesIsRefusedAndPipesAreCapped) {
  try {
    read_file_bounded("/dev/zero", 1000, "design file");
    FAIL() << "reading /dev/zero must fail";
  } catch (const FileError& error) {
    EXPECT_NE(std::string(error.what()).find("character device"), std::string::npos) << error.what();
  }
  TemporaryDirectory dir;
  EXPECT_THROW(read_file_bounded(dir.path(), 1000), FileError);  // a directory

  // A FIFO with no writer: an empty read at once, not a hang.
  const fs::path fifo = dir.path() / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(read_file_bounded(fifo, 1000), "");

  // A FIFO with a writer that never stops: the cap applies to what is read.
  const pid_t writer = ::fork();
  if (writer == 0) {
    std::signal(SIGPIPE, SIG_DFL);
    const int fd = ::open(fifo.c_str(), O_WRONLY);
    const std::string block(4096, '0');
    for (;;) {
      if (::write(fd, block.data(), block.size()) < 0) ::_exit(0);
    }
  }
  // Wait until the writer has the FIFO open, so the read sees its data (not an empty pipe).
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  try {
    read_file_bounded(fifo, 100000, "data file");
    ADD_FAILURE() << "an endless pipe was read to the end";
  } catch (const FileError& error) {
    EXPECT_EQ(error.kind(), FileError::Kind::too_large) << error.what();
  }
  ::kill(writer, SIGKILL);
  ::waitpid(writer, nullptr, 0);

  const fs::path big = dir.path() / "big.json";
  write_file_atomically(big, std::string(2000, ' '));
  try {
    read_file_bounded(big, 1000);
    FAIL();
  } catch (const FileError& error) {
    EXPECT_EQ(error.kind(), FileError::Kind::too_large);
  }
}

TEST(FileIo, OutputClashesAreFoundBeforeWriting) {
  TemporaryDirectory dir;
  const fs::path design = dir.path() / "design.json";
  write_file_atomically(design, "{}");
  const fs::path dotted = dir.path() / "." / "design.json";
  auto clashes = output_path_clashes({{"design file", design}}, {{"--csv", dotted}, {"--json", dir.path() / "out.json"}});
  ASSERT_EQ(clashes.size(), 1u);
  EXPECT_NE(clashes[0].find("--csv"), std::string::npos);
  EXPECT_NE(clashes[0].find("design file"), std::string::npos);

  // Two outputs on the same new file (relative and absolute spellings).
  const fs::path here = fs::current_path();
  fs::current_path(dir.path());
  clashes = output_path_clashes({}, {{"--csv", "map.csv"}, {"--svg", dir.path() / "map.csv"}});
  fs::current_path(here);
  ASSERT_EQ(clashes.size(), 1u);
  EXPECT_NE(clashes[0].find("same file"), std::string::npos);

  // Devices may be named twice (writing into them destroys nothing); empty paths are ignored.
  EXPECT_TRUE(output_path_clashes({}, {{"--csv", "/dev/null"}, {"--json", "/dev/null"}, {"--svg", ""}}).empty());
  EXPECT_TRUE(same_file(design, dotted));
  EXPECT_FALSE(same_file(design, dir.path() / "other.json"));
}

}  // namespace
}  // namespace gerotor
