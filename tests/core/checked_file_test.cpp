#include "io/checked_file.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace nefbm {

namespace {
std::string temp_dir() {
  const std::string d = "/tmp/nefbm_checked_" + std::to_string(::getpid());
  std::filesystem::create_directories(d);
  return d;
}

void overwrite_byte(const std::string& path, long offset, char value) {
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(offset);
  f.put(value);
}
}  // namespace

TEST(CheckedFile, RoundTripsAndRejectsEveryCorruption) {
  const std::string dir = temp_dir(), path = dir + "/a.table";
  const std::string payload(1000, 'x');
  const Hash128 key{1, 2};
  const long header = 64;
  write_checked_file(path, "TABLE", 3, payload, key);
  EXPECT_EQ(read_checked_file(path, "TABLE", 3, key).payload.value(), payload);
  EXPECT_EQ(read_checked_file(path, "ALIAS", 3, key).problem, "wrong artifact kind");
  EXPECT_EQ(read_checked_file(path, "TABLE", 4, key).problem, "format version 3");
  EXPECT_EQ(read_checked_file(dir + "/none", "TABLE", 3, key).problem, "missing");

  overwrite_byte(path, header + 500, 'y');  // one byte of payload
  EXPECT_EQ(read_checked_file(path, "TABLE", 3, key).problem, "bad checksum");

  write_checked_file(path, "TABLE", 3, payload, key);
  std::filesystem::resize_file(path, header + 999);  // truncated
  EXPECT_EQ(read_checked_file(path, "TABLE", 3, key).problem, "wrong size");
  std::filesystem::resize_file(path, 20);
  EXPECT_EQ(read_checked_file(path, "TABLE", 3, key).problem, "truncated header");
  overwrite_byte(path, 0, 'Z');
  EXPECT_FALSE(read_checked_file(path, "TABLE", 3, key).payload.has_value());
  std::filesystem::remove_all(dir);
}

// The key is in the header and covered by the checksum: a valid file made
// for another key is not served, and a key changed in place is corruption.
TEST(CheckedFile, AFileMadeForAnotherKeyIsAMiss) {
  const std::string dir = temp_dir(), path = dir + "/k.table";
  write_checked_file(path, "TABLE", 3, "payload", Hash128{1, 2});
  const CheckedRead other = read_checked_file(path, "TABLE", 3, Hash128{1, 3});
  EXPECT_FALSE(other.payload.has_value());
  EXPECT_EQ(other.problem.rfind("made for another key", 0), 0u) << other.problem;
  overwrite_byte(path, 32, '\x09');  // the key's first byte: 1 -> 9
  EXPECT_EQ(read_checked_file(path, "TABLE", 3, Hash128{9, 2}).problem, "bad checksum");
  // A file of the header before the key (version 0 there) is named as such.
  write_checked_file(path, "TABLE", 3, "payload", Hash128{1, 2});
  for (int i = 0; i < 4; ++i) overwrite_byte(path, 20 + i, 0);
  EXPECT_EQ(read_checked_file(path, "TABLE", 3, Hash128{1, 2}).problem.rfind("header version 0", 0), 0u);
  std::filesystem::remove_all(dir);
}

// A sealed folder copied whole over another's name (another report's key)
// is not sealed there.
TEST(CheckedFile, ASealedFolderIsSealedOnlyUnderItsOwnName) {
  namespace fs = std::filesystem;
  const std::string dir = temp_dir();
  fs::create_directories(dir + "/report/a");
  std::ofstream(dir + "/report/a/energy.json") << "{}";
  seal_folder(dir + "/report/a");
  EXPECT_TRUE(folder_sealed(dir + "/report/a"));
  fs::copy(dir + "/report/a", dir + "/report/b");
  EXPECT_FALSE(folder_sealed(dir + "/report/b"));
  std::filesystem::remove_all(dir);
}

}  // namespace nefbm
