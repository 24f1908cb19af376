#pragma once
// Runs the real nefbm binary through the shell, as a user or a script would.

#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

namespace nefbm::test {

struct CommandResult {
  int status = -1;
  std::string out, err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// `command` run by the shell (sh -c), `input` its stdin.
inline CommandResult run_shell(const std::string& command, const std::string& input = "") {
  const std::string base = "/tmp/nefbm_test_" + std::to_string(::getpid());
  { std::ofstream(base + ".in") << input; }
  const std::string cmd = "{ " + command + "\n} <" + base + ".in >" + base + ".out 2>" + base + ".err";
  const int raw = std::system(cmd.c_str());
  CommandResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(base + ".out");
  r.err = slurp(base + ".err");
  std::remove((base + ".in").c_str());
  std::remove((base + ".out").c_str());
  std::remove((base + ".err").c_str());
  return r;
}

// `args` is appended to the binary's path as shell words; `input` is its stdin.
inline CommandResult run_nefbm(const std::string& args, const std::string& input = "") {
  return run_shell(std::string(NEFBM_BIN) + " " + args, input);
}

}  // namespace nefbm::test
