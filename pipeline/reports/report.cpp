#include "reports/report.h"

#include <charconv>
#include <cstdarg>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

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

namespace {
std::vector<std::string> csv_cells(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) cells.emplace_back();
    else cells.back() += c;
  }
  return cells;
}

// A cell of a text column as text, of another column as an integer or a
// number; an empty cell (a value that does not exist) as null.
nlohmann::ordered_json cell_value(const std::string& text, bool is_text) {
  if (text.empty()) return nullptr;
  if (is_text) return text;
  long long i = 0;
  const char* end = text.data() + text.size();
  if (const auto [ptr, ec] = std::from_chars(text.data(), end, i); ec == std::errc() && ptr == end) return i;
  char* stop = nullptr;
  const double v = std::strtod(text.c_str(), &stop);
  if (stop == text.c_str() + text.size() && std::isfinite(v)) return v;
  return text;
}
}  // namespace

void write_table(const std::string& dir, const std::string& stem, const std::string& csv,
                 const std::set<std::string>& text_columns) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = csv_cells(line);
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = csv_cells(line);
    nlohmann::ordered_json row = nlohmann::ordered_json::object();
    for (size_t i = 0; i < header.size() && i < cells.size(); ++i)
      row[header[i]] = cell_value(cells[i], text_columns.count(header[i]) > 0);
    rows.push_back(std::move(row));
  }
  write_file_atomically(dir + "/" + stem + ".csv", csv);
  write_file_atomically(dir + "/" + stem + ".json", rows.dump(1) + "\n");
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

std::string counted(unsigned long long n, const char* noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

}  // namespace nefbm
