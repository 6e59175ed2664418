// The one atomic writer (schema/atomic_file.hpp): a write that the machine
// refuses (here a file-size limit, RLIMIT_FSIZE, which any user may lower)
// names the file and the system's cause, leaves the old file bitwise as it
// was and no temporary; a temporary left by a killed writer is cleared.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "bagnold/schema/atomic_file.hpp"

namespace fs = std::filesystem;
namespace schema = bagnold::schema;

namespace {

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t temporaries_in(const fs::path& dir) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().filename().string().find(".tmp-") != std::string::npos;
  return n;
}

struct TempDir {
  fs::path path;
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "bagnold-atomic-XXXXXX").string();
    path = ::mkdtemp(tmpl.data());
  }
  ~TempDir() { fs::remove_all(path); }
};

// The process's file-size limit lowered to `bytes` (SIGXFSZ ignored, so the
// write returns EFBIG instead of killing the test), restored on exit.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &old_);
    old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit lower = old_;
    lower.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &lower);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &old_);
    std::signal(SIGXFSZ, old_handler_);
  }

 private:
  rlimit old_{};
  void (*old_handler_)(int) = nullptr;
};

}  // namespace

TEST(AtomicFile, WritesAndReplacesWhole) {
  TempDir dir;
  const auto path = (dir.path / "a.txt").string();
  schema::write_file_atomically(path, "first\n");
  EXPECT_EQ(read_all(path), "first\n");
  const std::string big(100000, 'x');
  schema::write_file_atomically(path, big);
  EXPECT_EQ(read_all(path), big);
  EXPECT_EQ(temporaries_in(dir.path), 0u);
}

TEST(AtomicFile, FileTooLargeNamesTheFileAndKeepsTheOldOne) {
  TempDir dir;
  const auto path = (dir.path / "result.h5").string();
  const std::string old_bytes = "the previous result\n";
  schema::write_file_atomically(path, old_bytes);
  std::string message;
  {
    const FileSizeLimit limit(4096);
    try {
      schema::write_file_atomically(path, std::string(20000, 'y'));
    } catch (const schema::WriteError& e) {
      message = e.what();
    }
  }
  ASSERT_FALSE(message.empty()) << "a write past the file-size limit reported success";
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("File too large"), std::string::npos) << message;
  EXPECT_EQ(read_all(path), old_bytes);
  EXPECT_EQ(temporaries_in(dir.path), 0u);
}

TEST(AtomicFile, MissingFolderNamesTheCause) {
  TempDir dir;
  const auto path = (dir.path / "no-such-folder" / "x.csv").string();
  try {
    schema::write_file_atomically(path, "x");
    FAIL() << "wrote into a missing folder";
  } catch (const schema::WriteError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos) << e.what();
  }
}

// A writer killed mid-write leaves <path>.tmp-<pid>; the next write of the
// same file removes it. A live writer's temporary (this process's parent,
// which lives) and other files' temporaries are left alone.
TEST(AtomicFile, TemporaryOfAKilledWriterIsRemoved) {
  TempDir dir;
  const auto path = (dir.path / "summary.csv").string();
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) _exit(0);
  int status = 0;
  waitpid(child, &status, 0);  // reaped: its pid no longer lives
  const auto dead = path + ".tmp-" + std::to_string(child);
  const auto alive = path + ".tmp-" + std::to_string(getppid());
  const auto other = (dir.path / ("other.csv.tmp-" + std::to_string(child))).string();
  for (const auto& p : {dead, alive, other}) std::ofstream(p) << "partial";
  schema::write_file_atomically(path, "whole\n");
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(alive));
  EXPECT_TRUE(fs::exists(other));
  EXPECT_EQ(read_all(path), "whole\n");
}
