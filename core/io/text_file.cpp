#include "io/text_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "util/error.h"

namespace nefbm {

namespace {
std::string mib(size_t bytes) {
  return bytes % (size_t{1} << 20) == 0 ? std::to_string(bytes >> 20) + " MiB" : std::to_string(bytes) + " bytes";
}

class Closer {
 public:
  explicit Closer(int fd) : fd_(fd) {}
  ~Closer() {
    if (fd_ >= 0) ::close(fd_);
  }
  int release() {
    const int fd = fd_;
    fd_ = -1;
    return fd;
  }
  Closer(const Closer&) = delete;
  Closer& operator=(const Closer&) = delete;

 private:
  int fd_;
};

// `path` opened for reading once it is known to be a regular file; its size in `size`.
int open_regular(const std::string& path, off_t& size) {
  const FileLocation where{path, 0, 0};
  // Non-blocking: opening a FIFO with no writer returns at once instead of waiting.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    if (err == EISDIR) throw InputError(where, "", "is a folder, not a file");
    throw InputError(where, "", std::string("cannot open the file: ") + std::strerror(err));
  }
  Closer closer(fd);
  struct stat st;
  if (::fstat(fd, &st) != 0) throw InputError(where, "", std::string("cannot read the file: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw InputError(where, "", "is a folder, not a file");
  if (!S_ISREG(st.st_mode))
    throw InputError(where, "", std::string("is not a regular file (it is a ") +
                                    (S_ISFIFO(st.st_mode) ? "FIFO" : S_ISSOCK(st.st_mode) ? "socket" : "device") +
                                    "); only a regular file is read");
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  size = st.st_size;
  return closer.release();
}

}  // namespace

void require_regular_file(const std::string& path) {
  off_t size = 0;
  ::close(open_regular(path, size));
}

std::string read_text_file(const std::string& path, size_t max_bytes) {
  const FileLocation where{path, 0, 0};
  off_t size = 0;
  const int fd = open_regular(path, size);
  const Closer closer(fd);
  const auto too_big = [&](const std::string& how_big) {
    return InputError(where, "", "is " + how_big + "; a file of this kind is read up to " + mib(max_bytes) +
                                     " (jobs/README.md, \"Limits\")");
  };
  if (static_cast<unsigned long long>(size) > max_bytes) throw too_big(std::to_string(size) + " bytes");
  std::string bytes(static_cast<size_t>(size), '\0');
  size_t done = 0;
  for (;;) {
    if (done == bytes.size()) {
      if (bytes.size() > max_bytes) throw too_big("over " + mib(max_bytes) + " (it grew while read)");
      bytes.resize(std::min(bytes.size() + 65536, max_bytes + 1));  // the file grew since fstat
    }
    const ssize_t n = ::read(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(where, "", std::string("cannot read the file: ") + std::strerror(errno));
    if (n == 0) break;
    done += static_cast<size_t>(n);
  }
  bytes.resize(done);
  return bytes;
}

}  // namespace nefbm
