#pragma once
// The real nefbm binary as a child process the test controls: started without
// a shell (fork, then execv), its stdout and stderr in files, optionally under
// a file size limit or as another user, waited for with a deadline and killed
// with SIGKILL at any moment. run_command.h runs it to the end through the shell.

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <grp.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/run_command.h"

namespace nefbm::test {

struct ChildSetup {
  // RLIMIT_FSIZE in bytes. SIGXFSZ keeps its default action (which kills the
  // process), as under a shell's ulimit -f: nefbm must ignore it itself so that
  // a write past the limit fails with EFBIG.
  std::optional<rlim_t> max_file_size;
  // Runs as this user and group, with no supplementary groups (the test runs as root).
  std::optional<uid_t> uid;
  std::optional<gid_t> gid;
};

class Child {
 public:
  explicit Child(const std::vector<std::string>& args, const ChildSetup& setup = {}) {
    static std::atomic<int> counter{0};
    const std::string base = "/tmp/nefbm_child_" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
    out_path_ = base + ".out";
    err_path_ = base + ".err";
    // Everything the child needs is prepared here: after fork it makes system calls only.
    std::vector<std::string> argv_s{NEFBM_BIN};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    const rlimit limit{setup.max_file_size.value_or(RLIM_INFINITY), setup.max_file_size.value_or(RLIM_INFINITY)};
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      const int in = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
      const int out = ::open(out_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
      const int err = ::open(err_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
      if (in < 0 || out < 0 || err < 0 || ::dup2(in, 0) < 0 || ::dup2(out, 1) < 0 || ::dup2(err, 2) < 0) ::_exit(126);
      if (setup.max_file_size && (::signal(SIGXFSZ, SIG_DFL) == SIG_ERR || ::setrlimit(RLIMIT_FSIZE, &limit) != 0))
        ::_exit(126);
      if (setup.gid && (::setgroups(0, nullptr) != 0 || ::setgid(*setup.gid) != 0)) ::_exit(126);
      if (setup.uid && ::setuid(*setup.uid) != 0) ::_exit(126);
      ::execv(NEFBM_BIN, argv.data());
      ::_exit(127);
    }
    pidfd_ = static_cast<int>(::syscall(SYS_pidfd_open, pid_, 0));
    if (pidfd_ < 0) {  // no way to wait with a deadline (Linux before 5.3)
      kill();
      std::remove(out_path_.c_str());
      std::remove(err_path_.c_str());
      throw std::runtime_error("pidfd_open failed");
    }
  }
  ~Child() {
    if (!ended_) kill();
    if (pidfd_ >= 0) ::close(pidfd_);
    std::remove(out_path_.c_str());
    std::remove(err_path_.c_str());
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  // Waits until the child ends or `timeout` passes; true when it has ended.
  bool wait_for(std::chrono::duration<double> timeout) {
    if (ended_) return true;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      if (reap(WNOHANG)) return true;
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) return false;
      pollfd p{pidfd_, POLLIN, 0};
      if (::poll(&p, 1, static_cast<int>(left.count()) + 1) < 0 && errno != EINTR)
        throw std::runtime_error("poll on a pidfd failed");
    }
  }
  // SIGKILL, unless it has ended already, and reaped.
  void kill() {
    if (ended_) return;
    ::kill(pid_, SIGKILL);
    reap(0);
  }

  bool killed() const { return ended_ && WIFSIGNALED(status_) && WTERMSIG(status_) == SIGKILL; }
  // The exit status; -1 when it was ended by a signal (signal() says which) or runs still.
  int exit_status() const { return ended_ && WIFEXITED(status_) ? WEXITSTATUS(status_) : -1; }
  int signal() const { return ended_ && WIFSIGNALED(status_) ? WTERMSIG(status_) : 0; }
  std::string out() const { return slurp(out_path_); }
  std::string err() const { return slurp(err_path_); }

 private:
  bool reap(int flags) {
    int status = 0;
    pid_t r;
    do r = ::waitpid(pid_, &status, flags);
    while (r < 0 && errno == EINTR);
    if (r != pid_) return false;
    status_ = status;
    ended_ = true;
    return true;
  }

  pid_t pid_ = -1;
  int pidfd_ = -1;
  int status_ = 0;
  bool ended_ = false;
  std::string out_path_, err_path_;
};

// Runs the child to its end within `timeout`; one still running then is
// killed (signal() is then SIGKILL).
struct ChildRun {
  int status = -1;  // exit status, -1 when ended by a signal
  int signal = 0;
  bool timed_out = false;
  std::string out, err;
};

inline ChildRun run_child(const std::vector<std::string>& args, std::chrono::duration<double> timeout,
                          const ChildSetup& setup = {}) {
  Child c(args, setup);
  ChildRun r;
  r.timed_out = !c.wait_for(timeout);
  c.kill();
  r.status = c.exit_status();
  r.signal = c.signal();
  r.out = c.out();
  r.err = c.err();
  return r;
}

}  // namespace nefbm::test
