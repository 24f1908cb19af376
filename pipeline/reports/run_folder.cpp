#include "reports/run_folder.h"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>
#include <iterator>

namespace nefbm {

namespace fs = std::filesystem;

std::optional<std::string> read_file_if_present(const fs::path& p) {
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) return std::nullopt;
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string written_at(const fs::path& p) {
  std::error_code ec;
  const fs::file_time_type t = fs::last_write_time(p, ec);
  if (ec) return "";
  const auto sys = std::chrono::time_point_cast<std::chrono::system_clock::duration>(std::chrono::file_clock::to_sys(t));
  const std::time_t tt = std::chrono::system_clock::to_time_t(sys);
  std::tm tm{};
  gmtime_r(&tt, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", &tm);
  return buf;
}

std::optional<std::string> inside_run(const fs::path& dir, const std::string& output) {
  std::error_code ec1, ec2;
  const fs::path rel = fs::weakly_canonical(output, ec1).lexically_relative(fs::weakly_canonical(dir, ec2));
  if (ec1 || ec2 || rel.empty() || *rel.begin() == "..") return std::nullopt;
  return rel.generic_string();
}

bool inside_report(const std::string& file) {
  const fs::path p(file);
  if (file.empty() || p.is_absolute()) return false;
  return std::none_of(p.begin(), p.end(), [](const fs::path& part) { return part == ".."; });
}

}  // namespace nefbm
