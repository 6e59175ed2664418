#include "bagnold/schema/atomic_file.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace bagnold::schema {

namespace {

std::string folder_of(const std::string& path) {
  const auto slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string name_of(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// <name>.tmp-<pid> of a process that has ended: a writer killed mid-write.
// EPERM from kill() is a live process of another user: kept.
void remove_dead_temporaries(const std::string& path) {
  const std::string folder = folder_of(path);
  const std::string prefix = name_of(path) + ".tmp-";
  DIR* dir = ::opendir(folder.c_str());
  if (dir == nullptr) return;
  while (const dirent* e = ::readdir(dir)) {
    const std::string name = e->d_name;
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    char* end = nullptr;
    const long pid = std::strtol(name.c_str() + prefix.size(), &end, 10);
    if (*end != '\0' || pid <= 0 || pid == static_cast<long>(::getpid())) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    ::unlink((folder + "/" + name).c_str());
  }
  ::closedir(dir);
}

[[noreturn]] void fail(const std::string& path, const std::string& what, int err, const std::string& tmp) {
  if (!tmp.empty()) ::unlink(tmp.c_str());
  throw WriteError(path + ": " + what + ": " + std::strerror(err) + " (" + path +
                   (tmp.empty() ? " unchanged)" : " unchanged, its temporary removed)"));
}

}  // namespace

std::string temporary_of(const std::string& path) { return path + ".tmp-" + std::to_string(::getpid()); }

void write_file_atomically(const std::string& path, std::string_view bytes) {
  if (path.empty()) throw WriteError("cannot write a file of empty path");
  remove_dead_temporaries(path);
  const std::string tmp = temporary_of(path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(path, "cannot create its temporary " + tmp, errno, "");
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : EIO;
      ::close(fd);
      fail(path, "cannot write " + std::to_string(bytes.size()) + " bytes", err, tmp);
    }
    done += static_cast<std::size_t>(n);
  }
  // On filesystems that allocate late (NFS, some FUSE) a full disk shows only
  // here: neither is skipped.
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    fail(path, "cannot flush to disk", err, tmp);
  }
  if (::close(fd) != 0) fail(path, "cannot close", errno, tmp);
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail(path, "cannot rename " + tmp + " onto it", errno, tmp);
}

}  // namespace bagnold::schema
