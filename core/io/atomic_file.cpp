#include "io/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <vector>

namespace nefbm {

namespace {
[[noreturn]] void fail(const std::string& what, const std::string& path, int err) {
  throw WriteError("cannot " + what + " " + path + ": " + std::strerror(err));
}

std::atomic<unsigned> g_counter{0};

// Computed once: the name cannot change under a running process's temporaries.
const std::string& host_name() {
  static const std::string host = [] {
    char buf[256] = "";
    if (::gethostname(buf, sizeof buf - 1) != 0 || buf[0] == '\0') return std::string("unknown");
    std::string h(buf);
    std::replace_if(h.begin(), h.end(), [](char c) { return c == '.' || c == '/'; }, '_');
    return h;
  }();
  return host;
}

std::vector<std::string_view> split_dots(std::string_view s) {
  std::vector<std::string_view> parts;
  for (size_t dot; (dot = s.find('.')) != std::string_view::npos; s.remove_prefix(dot + 1)) parts.push_back(s.substr(0, dot));
  parts.push_back(s);
  return parts;
}

bool is_number(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

struct Writer {
  std::string host;
  pid_t pid = 0;
};

// Who wrote a temporary, from its name (temporary_name(), or the form before
// hosts were named); nothing for a name of neither form, which is left alone.
std::optional<Writer> writer_of(const std::string& name) {
  const size_t at = name.rfind(".tmp.");
  if (at == std::string::npos) return std::nullopt;
  const std::vector<std::string_view> f = split_dots(std::string_view(name).substr(at + 5));
  Writer w;
  std::string_view pid;
  if (f.size() == 3 && !f[0].empty() && is_number(f[1]) && is_number(f[2])) {
    w.host = f[0];
    pid = f[1];
  } else if ((f.size() == 1 || (f.size() == 2 && is_number(f[1]))) && is_number(f[0])) {
    w.host = host_name();
    pid = f[0];
  } else {
    return std::nullopt;
  }
  const auto r = std::from_chars(pid.data(), pid.data() + pid.size(), w.pid);
  if (r.ec != std::errc() || w.pid <= 0) return std::nullopt;
  return w;
}
}  // namespace

std::string temporary_name(const std::string& path) {
  return path + ".tmp." + host_name() + "." + std::to_string(::getpid()) + "." + std::to_string(g_counter++);
}

void write_file_atomically(const std::string& path, std::string_view bytes, Durability durability) {
  const std::filesystem::path final_path(path);
  std::error_code ec;
  if (final_path.has_parent_path()) {
    std::filesystem::create_directories(final_path.parent_path(), ec);
    if (ec) fail("create the folder of", path, ec.value());
  }
  const std::string tmp = temporary_name(path);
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
    const std::optional<Writer> w = writer_of(it->path().filename().string());
    if (!w || w->host != host_name() || w->pid == ::getpid()) continue;
    if (::kill(w->pid, 0) == 0 || errno != ESRCH) continue;  // its writer may still run
    std::error_code rm;
    if (std::filesystem::remove(it->path(), rm)) ++removed;
  }
  return removed;
}

}  // namespace nefbm
