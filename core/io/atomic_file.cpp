#include "io/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace nefbm {

namespace {
[[noreturn]] void fail(const std::string& what, const std::string& path, int err) {
  throw WriteError("cannot " + what + " " + path + ": " + std::strerror(err));
}

std::atomic<unsigned> g_counter{0};
}  // namespace

void write_file_atomically(const std::string& path, std::string_view bytes, Durability durability) {
  const std::filesystem::path final_path(path);
  std::error_code ec;
  if (final_path.has_parent_path()) {
    std::filesystem::create_directories(final_path.parent_path(), ec);
    if (ec) fail("create the folder of", path, ec.value());
  }
  // Unique per process and call, so concurrent writers never share a temporary.
  const std::string tmp = path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(g_counter++);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("write", path, errno);
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      fail("write", path, err);
    }
    done += static_cast<size_t>(n);
  }
  if ((durability == Durability::flush && ::fsync(fd) != 0) || ::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    fail("write", path, err);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    fail("rename into place", path, err);
  }
}

int remove_stale_temporaries(const std::string& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return 0;
  int removed = 0;
  for (auto it = std::filesystem::recursive_directory_iterator(dir, ec); !ec && it != std::filesystem::recursive_directory_iterator();
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const size_t at = name.rfind(".tmp.");
    if (at == std::string::npos) continue;
    // name.tmp.<pid>.<n>
    const long pid = std::strtol(name.c_str() + at + 5, nullptr, 10);
    if (pid <= 0 || pid == ::getpid()) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // its writer may still run
    std::error_code rm;
    if (std::filesystem::remove(it->path(), rm)) ++removed;
  }
  return removed;
}

}  // namespace nefbm
