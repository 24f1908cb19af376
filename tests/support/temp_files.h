#pragma once
// Temporary folders and whole-file reads and writes for tests. Folders live
// under /tmp/nefbm_<kind>_<pid>/<test> so parallel test processes never meet.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace nefbm::test {

inline std::string temp_dir(const std::string& kind, const std::string& test) {
  const std::string d = "/tmp/nefbm_" + kind + "_" + std::to_string(::getpid()) + "/" + test;
  std::filesystem::create_directories(d);
  return d;
}

// The test's folder, and the process's folder above it once it is empty.
inline void remove_temp_dir(const std::string& dir) {
  std::filesystem::remove_all(dir);
  std::error_code ec;
  std::filesystem::remove(std::filesystem::path(dir).parent_path(), ec);
}

inline int files_in(const std::string& dir) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) (void)e, ++n;
  return n;
}

inline void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

inline std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A folder removed with everything in it when the test ends.
struct TempDir {
  std::string path;
  explicit TempDir(const std::string& kind) : path(temp_dir(kind, "t")) {}
  ~TempDir() { remove_temp_dir(path); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

// A temporary folder that spec files (jobs, scenes) are written into.
struct SpecDir : TempDir {
  using TempDir::TempDir;
  // Writes `text` to <path>/<name>; returns that path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::string p = path + "/" + name;
    std::ofstream(p) << text;
    return p;
  }
};

}  // namespace nefbm::test
