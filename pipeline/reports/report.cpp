#include "reports/report.h"

#include <cstdarg>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"

namespace nefbm {

namespace {
nlohmann::ordered_json files(const std::vector<ReportFile>& list, bool rows) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const ReportFile& f : list) {
    nlohmann::ordered_json e = {{"file", f.file}, {"caption", f.caption}};
    if (rows) e["preview_rows"] = f.preview_rows;
    a.push_back(e);
  }
  return a;
}
}  // namespace

void write_summary(const std::string& dir, const ReportSummary& s) {
  nlohmann::ordered_json j = {{"kind", s.kind}, {"title", s.title}, {"summary", s.summary},
                              {"flags", nlohmann::ordered_json::array()}, {"sections", nlohmann::ordered_json::array()}};
  for (const ReportFlag& f : s.flags) j["flags"].push_back({{"level", f.level}, {"text", f.text}});
  for (const ReportSection& sec : s.sections)
    j["sections"].push_back({{"title", sec.title}, {"text", sec.text}, {"figures", files(sec.figures, false)},
                             {"tables", files(sec.tables, true)}, {"data", files(sec.data, false)}});
  write_file_atomically(dir + "/summary.json", j.dump(1) + "\n");
}

std::string format(const char* fmt, ...) {
  va_list a, b;
  va_start(a, fmt);
  va_copy(b, a);
  const int n = std::vsnprintf(nullptr, 0, fmt, a);
  va_end(a);
  std::string out(n > 0 ? static_cast<size_t>(n) : 0, '\0');
  if (n > 0) std::vsnprintf(out.data(), out.size() + 1, fmt, b);
  va_end(b);
  return out;
}

}  // namespace nefbm
