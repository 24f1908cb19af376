#include "io/atomic_file.h"

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>

#include <gtest/gtest.h>

#include "support/temp_files.h"

namespace nefbm {

namespace {

// A pid no process on this machine has: a child that has exited and been reaped.
pid_t ended_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  ::waitpid(pid, nullptr, 0);
  return pid;
}

}  // namespace

TEST(AtomicFile, LeavesNoTemporaryAndReportsFailures) {
  test::TempDir d("atomic_file");
  const std::string& dir = d.path;
  write_file_atomically(dir + "/sub/f.txt", "hello");
  std::ifstream in(dir + "/sub/f.txt");
  std::string s;
  in >> s;
  EXPECT_EQ(s, "hello");
  EXPECT_EQ(test::files_in(dir + "/sub"), 1);
  // A folder that cannot be written: a clear error naming the path, nothing left behind.
  if (::geteuid() != 0) {
    std::filesystem::permissions(dir + "/sub", std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
    EXPECT_THROW(write_file_atomically(dir + "/sub/g.txt", "x"), std::runtime_error);
    std::filesystem::permissions(dir + "/sub", std::filesystem::perms::owner_all);
  }
  try {
    write_file_atomically("/proc/nefbm-cannot/f.txt", "x");
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/nefbm-cannot/f.txt"), std::string::npos);
  }
}

// <path>.tmp.<host>.<pid>.<n>: the host without '.' or '/', so the name splits
// back into host, pid and counter; a new counter for each call.
TEST(AtomicFile, TemporariesNameTheirHostAndProcess) {
  const std::string a = temporary_name("d/x.tile"), b = temporary_name("d/x.tile");
  EXPECT_NE(a, b);
  ASSERT_EQ(a.rfind("d/x.tile.tmp.", 0), 0u) << a;
  const std::string rest = a.substr(std::string("d/x.tile.tmp.").size());
  const size_t dot = rest.find('.');
  ASSERT_NE(dot, std::string::npos) << a;
  const std::string host = rest.substr(0, dot);
  EXPECT_FALSE(host.empty());
  EXPECT_EQ(host.find('/'), std::string::npos) << host;
  const std::string pid_n = rest.substr(dot + 1);
  EXPECT_EQ(pid_n.substr(0, pid_n.find('.')), std::to_string(::getpid())) << a;
  EXPECT_EQ(pid_n.find('.', pid_n.find('.') + 1), std::string::npos) << a;
}

// Only this machine's writers are judged by their pid, and only ended ones
// lose their temporaries; another machine's, on a shared folder, stay.
TEST(AtomicFile, SweepsOnlyTheTemporariesOfThisMachinesEndedWriters) {
  test::TempDir d("atomic_file");
  const std::string probe = temporary_name("x");
  const std::string host = probe.substr(6, probe.find('.', 6) - 6);  // x.tmp.<host>.<pid>.<n>
  const std::string ended = std::to_string(ended_pid()), running = std::to_string(::getppid());
  const std::map<std::string, bool> removed{
      {"a.tile.tmp." + host + "." + ended + ".0", true},
      {"b.tile.tmp." + host + "." + running + ".3", false},
      {"c.tile.tmp." + host + "." + std::to_string(::getpid()) + ".1", false},  // our own
      {"d.tile.tmp.elsewhere." + ended + ".0", false},  // its pid says nothing here
      {"e.tile.tmp." + ended + ".7", true},   // named before hosts were: taken as this machine's
      {"latest.tmp." + ended, true},          // the old name of a `latest` being repointed
      {"f.spp.tmp." + ended + ".some.host", false},  // neither form: left alone
      {"g.tile", false},
  };
  std::filesystem::create_directories(d.path + "/sub");
  for (const auto& [name, gone] : removed) test::write_bytes(d.path + "/sub/" + name, "x");
  EXPECT_EQ(remove_stale_temporaries(d.path), 3);
  for (const auto& [name, gone] : removed) EXPECT_EQ(std::filesystem::exists(d.path + "/sub/" + name), !gone) << name;
}

}  // namespace nefbm
