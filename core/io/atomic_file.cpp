#include "io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <climits>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <utility>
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

namespace {

namespace fs = std::filesystem;

class Fd {
 public:
  explicit Fd(int fd = -1) : fd_(fd) {}
  Fd(Fd&& o) noexcept : fd_(std::exchange(o.fd_, -1)) {}
  Fd& operator=(Fd&& o) noexcept {
    std::swap(fd_, o.fd_);
    return *this;
  }
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }

 private:
  int fd_;
};

struct Root {
  fs::path given, resolved;  // absolute and lexically normal; resolved follows links
};

std::mutex g_root_mutex;
Root g_root;

fs::path normal_absolute(const fs::path& p) {
  std::error_code ec;
  fs::path a = fs::absolute(p, ec);
  if (ec) a = p;
  a = a.lexically_normal();
  if (!a.has_filename() && a != a.root_path()) a = a.parent_path();
  return a;
}

// `path` relative to `root` when it lies at or below it, else nothing.
std::optional<fs::path> below(const fs::path& root, const fs::path& path) {
  if (root.empty()) return std::nullopt;
  const fs::path rel = path.lexically_relative(root);
  if (rel.empty() || *rel.begin() == "..") return std::nullopt;
  return rel;
}

// The folder `dir` opened for creating files in, its missing parts made.
// Below the confinement root: walked from the root's folder one component at
// a time with O_NOFOLLOW; a symbolic link met on the way is read and its
// target walked the same way if it stays below the root (a relative link
// whose `..` do not climb past the root, or an absolute one into the root),
// else refused. Never is a path opened by name below the root, so a link
// swapped in after a check cannot lead out. Elsewhere by path. `path` names
// the write in messages.
Fd open_folder(const fs::path& dir, const std::string& path) {
  Root root;
  {
    std::lock_guard<std::mutex> lock(g_root_mutex);
    root = g_root;
  }
  const fs::path d = normal_absolute(dir.empty() ? fs::path(".") : dir);  // "x.exr": the working folder
  std::optional<fs::path> rel = below(root.given, d);
  fs::path base = root.given;
  if (!rel) {
    rel = below(root.resolved, d);
    base = root.resolved;
  }
  std::error_code ec;
  if (!rel) {
    fs::create_directories(d, ec);
    if (ec) fail("create the folder of", path, ec.value());
    Fd fd(::open(d.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
    if (fd.get() < 0) fail("open the folder of", path, errno);
    return fd;
  }
  fs::create_directories(base, ec);
  if (ec) fail("create the results root for", path, ec.value());
  std::vector<Fd> open;  // the root's folder, then each component's
  open.emplace_back(::open(base.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (open.back().get() < 0) fail("open the results root for", path, errno);
  std::vector<std::string> reached;  // components below the root, links resolved
  std::vector<std::string> pending;  // still to walk, last one first
  for (const fs::path& part : *rel) pending.insert(pending.begin(), part.string());
  const auto where = [&] {
    fs::path p = base;
    for (const std::string& r : reached) p /= r;
    return p.string();
  };
  const auto escapes = [&](const std::string& link) {
    return WriteError("cannot write " + path + ": " + link + " is a symbolic link leading out of the results root " +
                      base.string() + ", and nothing is written through one");
  };
  for (int links = 0, turns = 0; !pending.empty(); ++turns) {
    if (turns > 4096) fail("open the folder of", path, ELOOP);  // a folder removed as fast as it is made
    const std::string part = pending.back();
    pending.pop_back();
    if (part.empty() || part == ".") continue;
    if (part == "..") {
      if (reached.empty()) throw escapes(where());
      reached.pop_back();
      open.pop_back();
      continue;
    }
    const int at = open.back().get();
    Fd next(::openat(at, part.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
    if (next.get() >= 0) {
      open.push_back(std::move(next));
      reached.push_back(part);
      continue;
    }
    const int err = errno;
    const std::string here = (fs::path(where()) / part).string();
    struct stat st;
    if (::fstatat(at, part.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISLNK(st.st_mode)) {
      if (++links > 40) fail("open the folder of", path, ELOOP);
      std::string target(PATH_MAX, '\0');
      const ssize_t n = ::readlinkat(at, part.c_str(), target.data(), target.size());
      if (n < 0) fail("open the folder of", path, errno);
      target.resize(static_cast<size_t>(n));
      fs::path t(target);
      if (t.is_absolute()) {
        std::optional<fs::path> inside = below(root.given, t.lexically_normal());
        if (!inside) inside = below(root.resolved, t.lexically_normal());
        if (!inside) throw escapes(here);
        reached.clear();
        open.resize(1);
        t = *inside;
      }
      std::vector<std::string> parts;
      for (const fs::path& q : t) parts.push_back(q.string());
      pending.insert(pending.end(), parts.rbegin(), parts.rend());
      continue;
    }
    if (err != ENOENT) fail("create the folder of", path, err);  // ENOTDIR: a file stands where a folder goes
    if (::mkdirat(at, part.c_str(), 0755) != 0 && errno != EEXIST) fail("create the folder of", path, errno);
    pending.push_back(part);  // opened (and checked) on the next turn
  }
  return std::move(open.back());
}

// A finished temporary in `dir` holding `bytes`; returns its name.
std::string write_temporary(const Fd& dir, const std::string& path, std::string_view bytes, Durability durability) {
  const std::string tmp = fs::path(temporary_name(path)).filename().string();
  const int fd = ::openat(dir.get(), tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) fail("write", path, errno);
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      ::unlinkat(dir.get(), tmp.c_str(), 0);
      fail("write", path, err);
    }
    done += static_cast<size_t>(n);
  }
  if ((durability == Durability::flush && ::fsync(fd) != 0) || ::close(fd) != 0) {
    const int err = errno;
    ::unlinkat(dir.get(), tmp.c_str(), 0);
    fail("write", path, err);
  }
  return tmp;
}

std::string leaf_name(const std::string& path) {
  const fs::path name = fs::path(path).filename();
  if (name.empty() || name == "." || name == "..") throw WriteError("cannot write " + path + ": it names a folder");
  return name.string();
}

}  // namespace

void confine_writes_to(const std::string& root) {
  Root r;
  if (!root.empty()) {
    r.given = normal_absolute(root);
    std::error_code ec;
    r.resolved = fs::weakly_canonical(r.given, ec);
    if (ec) r.resolved.clear();
  }
  std::lock_guard<std::mutex> lock(g_root_mutex);
  g_root = std::move(r);
}

void write_file_atomically(const std::string& path, std::string_view bytes, Durability durability) {
  const std::string name = leaf_name(path);
  const Fd dir = open_folder(fs::path(path).parent_path(), path);
  const std::string tmp = write_temporary(dir, path, bytes, durability);
  if (::renameat(dir.get(), tmp.c_str(), dir.get(), name.c_str()) != 0) {
    const int err = errno;
    ::unlinkat(dir.get(), tmp.c_str(), 0);
    fail("rename into place", path, err);
  }
}

bool write_file_once(const std::string& path, std::string_view bytes) {
  const std::string name = leaf_name(path);
  const Fd dir = open_folder(fs::path(path).parent_path(), path);
  const std::string tmp = write_temporary(dir, path, bytes, Durability::flush);
  const int linked = ::linkat(dir.get(), tmp.c_str(), dir.get(), name.c_str(), 0);
  const int err = errno;
  ::unlinkat(dir.get(), tmp.c_str(), 0);
  if (linked != 0 && err != EEXIST) fail("write", path, err);
  return linked == 0;
}

void create_folders(const std::string& path) { open_folder(path, path); }

void remove_file(const std::string& path) {
  const std::string name = leaf_name(path);
  const Fd dir = open_folder(fs::path(path).parent_path(), path);
  if (::unlinkat(dir.get(), name.c_str(), 0) != 0 && errno != ENOENT) fail("remove", path, errno);
}

void point_link(const std::string& link, const std::string& target) {
  const std::string name = leaf_name(link);
  const Fd dir = open_folder(fs::path(link).parent_path(), link);
  const std::string tmp = fs::path(temporary_name(link)).filename().string();
  if (::symlinkat(target.c_str(), dir.get(), tmp.c_str()) != 0) fail("create the link", link, errno);
  if (::renameat(dir.get(), tmp.c_str(), dir.get(), name.c_str()) != 0) {
    const int err = errno;
    ::unlinkat(dir.get(), tmp.c_str(), 0);
    if (err == EISDIR || err == ENOTEMPTY || err == EEXIST)
      throw WriteError("cannot point " + link + " at " + target + ": " + link +
                       " is a real folder, not the link nefbm keeps there; move it away");
    fail("rename into place", link, err);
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
