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

namespace nefbm {

namespace {
// Writes confined to `root` for one test.
struct Confined {
  explicit Confined(const std::string& root) { confine_writes_to(root); }
  ~Confined() { confine_writes_to(""); }
};
}  // namespace

// A symbolic link at any depth below the results root that leads out of it
// stops a write, a folder or a link there; nothing appears where it points.
// A link that stays below the root is followed; the root itself may be a
// link, and a path outside the root is written as named.
TEST(AtomicFile, NoWriteLeavesTheResultsRootThroughALink) {
  namespace fs = std::filesystem;
  test::TempDir d("atomic_confine");
  const std::string outside = d.path + "/outside", real_root = d.path + "/real";
  fs::create_directories(outside);
  fs::create_directories(real_root);
  fs::create_directory_symlink(real_root, d.path + "/root");
  const std::string root = d.path + "/root";
  const Confined confined(root);
  for (const std::string level : {"job", "job/run", "job/run/scene", "cache", "cache/table"}) {
    fs::create_directories(root + "/" + level);
    fs::remove(root + "/" + level);
    fs::create_directory_symlink(outside, root + "/" + level);
    for (const std::string& below : {std::string("f.exr"), std::string("deeper/f.exr")}) {
      try {
        write_file_atomically(root + "/" + level + "/" + below, "x");
        ADD_FAILURE() << level << "/" << below;
      } catch (const WriteError& e) {
        EXPECT_NE(std::string(e.what()).find(level + " is a symbolic link leading out of the results root"),
                  std::string::npos)
            << e.what();
      }
    }
    EXPECT_THROW(create_folders(root + "/" + level + "/sub"), WriteError) << level;
    EXPECT_THROW(point_link(root + "/" + level + "/latest", "run"), WriteError) << level;
    EXPECT_THROW(write_file_once(root + "/" + level + "/x.spp", "1"), WriteError) << level;
    test::write_bytes(outside + "/kept.spp", "outside");
    EXPECT_THROW(remove_file(root + "/" + level + "/kept.spp"), WriteError) << level;
    fs::remove(outside + "/kept.spp");
    // The same folder reached by its resolved path is confined too.
    EXPECT_THROW(write_file_atomically(real_root + "/" + level + "/f.exr", "x"), WriteError) << level;
    EXPECT_EQ(test::files_in(outside), 0) << level;
    fs::remove(root + "/" + level);
  }
  write_file_atomically(root + "/job/run/scene/image.exr", "ok");
  EXPECT_EQ(test::read_bytes(real_root + "/job/run/scene/image.exr"), "ok");
  fs::create_directory_symlink("../run", root + "/job/run/inner");       // stays below the root
  fs::create_directory_symlink(real_root + "/job", root + "/absolute");  // absolute, into the root
  fs::create_directory_symlink("../../../outside", root + "/job/run/up");
  write_file_atomically(root + "/job/run/inner/scene/b.exr", "b");
  write_file_atomically(root + "/absolute/run/c.exr", "c");
  EXPECT_EQ(test::read_bytes(real_root + "/job/run/scene/b.exr"), "b");
  EXPECT_EQ(test::read_bytes(real_root + "/job/run/c.exr"), "c");
  EXPECT_THROW(write_file_atomically(root + "/job/run/up/d.exr", "d"), WriteError);
  EXPECT_EQ(test::files_in(outside), 0);
  write_file_atomically(outside + "/chosen.exr", "mine");  // not below the root: as named
  EXPECT_EQ(test::read_bytes(outside + "/chosen.exr"), "mine");
  const fs::path cwd = fs::current_path();
  fs::current_path(outside);
  write_file_atomically("bare.exr", "here");  // a bare name: the working folder
  fs::current_path(cwd);
  EXPECT_EQ(test::read_bytes(outside + "/bare.exr"), "here");
}

TEST(AtomicFile, PointLinkReplacesALinkButNotAFolder) {
  namespace fs = std::filesystem;
  test::TempDir d("atomic_link");
  const Confined confined(d.path);
  point_link(d.path + "/job/latest", "monday");
  point_link(d.path + "/job/latest", "tuesday");
  EXPECT_EQ(fs::read_symlink(d.path + "/job/latest"), "tuesday");
  fs::remove(d.path + "/job/latest");
  fs::create_directories(d.path + "/job/latest/kept");
  try {
    point_link(d.path + "/job/latest", "wednesday");
    ADD_FAILURE();
  } catch (const WriteError& e) {
    EXPECT_NE(std::string(e.what()).find("is a real folder"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_directory(d.path + "/job/latest/kept"));
  EXPECT_EQ(test::files_in(d.path + "/job"), 1);  // no temporary link left
}

TEST(AtomicFile, WriteFileOnceKeepsTheFirstWriter) {
  test::TempDir d("atomic_once");
  EXPECT_TRUE(write_file_once(d.path + "/b/x.spp", "first"));
  EXPECT_FALSE(write_file_once(d.path + "/b/x.spp", "second"));
  EXPECT_EQ(test::read_bytes(d.path + "/b/x.spp"), "first");
  EXPECT_EQ(test::files_in(d.path + "/b"), 1);
}

}  // namespace nefbm
