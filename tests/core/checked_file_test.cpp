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
  write_checked_file(path, "TABLE", 3, payload);
  EXPECT_EQ(read_checked_file(path, "TABLE", 3).payload.value(), payload);
  EXPECT_EQ(read_checked_file(path, "ALIAS", 3).problem, "wrong artifact kind");
  EXPECT_EQ(read_checked_file(path, "TABLE", 4).problem, "format version 3");
  EXPECT_EQ(read_checked_file(dir + "/none", "TABLE", 3).problem, "missing");

  overwrite_byte(path, 48 + 500, 'y');  // one byte of payload
  EXPECT_EQ(read_checked_file(path, "TABLE", 3).problem, "bad checksum");

  write_checked_file(path, "TABLE", 3, payload);
  std::filesystem::resize_file(path, 48 + 999);  // truncated
  EXPECT_EQ(read_checked_file(path, "TABLE", 3).problem, "wrong size");
  std::filesystem::resize_file(path, 20);
  EXPECT_EQ(read_checked_file(path, "TABLE", 3).problem, "truncated header");
  overwrite_byte(path, 0, 'Z');
  EXPECT_FALSE(read_checked_file(path, "TABLE", 3).payload.has_value());
  std::filesystem::remove_all(dir);
}

}  // namespace nefbm
